<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: AGPL-3.0-or-later -->
<executable>
  <category>Cardiac</category>
  <title>MedialABC Territories</title>
  <description><![CDATA[Coronary territories after Medial-ABC: the medial axis of each coronary artery model from the constrained Delaunay tetrahedralization of its surface, its segments, the artery and left-ventricle myocardium split into matching territories, and the myocardium at risk downstream of obstruction points (volume in mL and fraction of the LV).]]></description>
  <version>@PROJECT_VERSION@</version>
  <contributor>MedialABC contributors</contributor>
  <license>AGPL-3.0-or-later</license>
  <acknowledgements><![CDATA[Implements Medial-ABC, an algorithm for the correspondence between myocardium and coronary artery mesh models based on the medial axis of the coronary artery. Uses TetGen (AGPL-3.0), CGAL, Eigen and VTK.]]></acknowledgements>
  <parameters>
    <label>Inputs</label>
    <description><![CDATA[Artery and left-ventricle surface models, and where each artery starts.]]></description>
    <geometry type="model" fileExtensions=".vtp">
      <name>artery1</name>
      <label>Artery 1</label>
      <longflag>artery1</longflag>
      <channel>input</channel>
      <description><![CDATA[Closed surface of the first coronary artery tree (for example the LCA), or one surface holding the aortic root and both trees.]]></description>
    </geometry>
    <point multiple="true" coordinateSystem="ras">
      <name>root1</name>
      <label>Artery 1 root</label>
      <longflag>root1</longflag>
      <description><![CDATA[The ostium of artery 1: a point on or inside its surface near where it leaves the aorta. Several points (one per tree on a shared surface) give a forest.]]></description>
    </point>
    <geometry type="model" fileExtensions=".vtp">
      <name>artery2</name>
      <label>Artery 2</label>
      <longflag>artery2</longflag>
      <channel>input</channel>
      <description><![CDATA[Closed surface of the second coronary artery tree (for example the RCA); optional.]]></description>
    </geometry>
    <point multiple="true" coordinateSystem="ras">
      <name>root2</name>
      <label>Artery 2 root</label>
      <longflag>root2</longflag>
      <description><![CDATA[The ostium of artery 2.]]></description>
    </point>
    <geometry type="model" fileExtensions=".vtp">
      <name>lv</name>
      <label>Left ventricle</label>
      <longflag>lv</longflag>
      <channel>input</channel>
      <description><![CDATA[Closed surface of the left-ventricle myocardium; needed for the LV territories and the myocardium at risk.]]></description>
    </geometry>
  </parameters>
  <parameters>
    <label>Inputs from a segmentation</label>
    <description><![CDATA[Instead of models: a labelmap volume and which of its labels is each artery and the LV. Each label's surface is made as `medialabc mesh` makes it (discrete flying edges, windowed-sinc smoothing, the largest piece, in LPS). An input is a model or a label, not both.]]></description>
    <image type="label" fileExtensions=".nrrd,.seg.nrrd,.nii,.nii.gz,.mha,.mhd">
      <name>labelmap</name>
      <label>Labelmap</label>
      <longflag>labelmap</longflag>
      <channel>input</channel>
      <description><![CDATA[A segmentation as a labelmap volume (NRRD, Slicer's .seg.nrrd, NIfTI or MetaImage), its geometry honoured.]]></description>
    </image>
    <string>
      <name>artery1Label</name>
      <label>Artery 1 label</label>
      <longflag>artery1Label</longflag>
      <description><![CDATA[The label of artery 1 in the labelmap: its value, or a .seg.nrrd segment name. Its root is given as for a model (Artery 1 root), or found at the aorta (Aorta label).]]></description>
      <default></default>
    </string>
    <string>
      <name>artery2Label</name>
      <label>Artery 2 label</label>
      <longflag>artery2Label</longflag>
      <description><![CDATA[The label of artery 2 in the labelmap (value or segment name); optional.]]></description>
      <default></default>
    </string>
    <string>
      <name>lvLabel</name>
      <label>Left ventricle label</label>
      <longflag>lvLabel</longflag>
      <description><![CDATA[The label of the left-ventricle myocardium in the labelmap (value or segment name); optional.]]></description>
      <default></default>
    </string>
    <string>
      <name>aortaLabel</name>
      <label>Aorta label</label>
      <longflag>aortaLabel</longflag>
      <description><![CDATA[The label of the aorta in the labelmap (value or segment name); optional. An artery given as a label without a root is then rooted at its ostium, where its label touches the aorta's (the point chosen is printed).]]></description>
      <default></default>
    </string>
  </parameters>
  <parameters>
    <label>Medial axis</label>
    <description><![CDATA[Thresholds of hair shaving and straightening (paper appendices A and B).]]></description>
    <double>
      <name>deltaMin</name>
      <label>Hair shaving threshold (mm)</label>
      <longflag>deltaMin</longflag>
      <description><![CDATA[Hair shaving drops branches whose delta (how much the distance to the wall grows along them) is below this length. 0 = automatic: the mean delta.]]></description>
      <default>0</default>
      <constraints>
        <minimum>0</minimum>
        <maximum>10</maximum>
        <step>0.05</step>
      </constraints>
    </double>
    <double>
      <name>thetaMaxPercentile</name>
      <label>Straightening percentile</label>
      <longflag>thetaMaxPercentile</longflag>
      <description><![CDATA[Straightening removes degree-2 nodes whose nodal angle exceeds theta_max, this percentile of the log-normal fit of the nodal angles. Strictly between 0 and 100.]]></description>
      <default>95</default>
      <constraints>
        <minimum>50</minimum>
        <maximum>99.9</maximum>
        <step>0.1</step>
      </constraints>
    </double>
    <string-enumeration>
      <name>assignment</name>
      <label>Assignment</label>
      <longflag>assignment</longflag>
      <description><![CDATA[How artery and LV tets are assigned to medial-axis nodes: the exact nearest node, or the paper's seed-propagate-resolve heuristic.]]></description>
      <default>nearest</default>
      <element>nearest</element>
      <element>paper</element>
    </string-enumeration>
    <boolean>
      <name>repair</name>
      <label>Repair meshes</label>
      <longflag>repair</longflag>
      <description><![CDATA[Fill small holes and drop tiny components instead of refusing such a mesh (every repair is reported).]]></description>
      <default>false</default>
    </boolean>
  </parameters>
  <parameters>
    <label>Obstruction</label>
    <description><![CDATA[Where the arteries are obstructed.]]></description>
    <point multiple="true" coordinateSystem="ras">
      <name>obstruction</name>
      <label>Obstruction points</label>
      <longflag>obstruction</longflag>
      <description><![CDATA[Points on the arteries (within 5 mm of a wall). The myocardium at risk is everything supplied downstream of any of them.]]></description>
    </point>
  </parameters>
  <parameters>
    <label>Outputs</label>
    <description><![CDATA[Models and the segment table.]]></description>
    <geometry type="model" fileExtensions=".vtp">
      <name>centerline</name>
      <label>Centerline</label>
      <longflag>centerline</longflag>
      <channel>output</channel>
      <description><![CDATA[The medial axes: a polyline per segment; point data Radius (mm) and NodeId, cell data SegmentId, ParentSegmentId and ArteryId.]]></description>
    </geometry>
    <geometry type="model" fileExtensions=".vtp">
      <name>arteryTerritories</name>
      <label>Artery territories</label>
      <longflag>arteryTerritories</longflag>
      <channel>output</channel>
      <description><![CDATA[The artery surfaces with cell data SegmentId and ArteryId.]]></description>
    </geometry>
    <geometry type="model" fileExtensions=".vtp">
      <name>lvTerritories</name>
      <label>LV territories</label>
      <longflag>lvTerritories</longflag>
      <channel>output</channel>
      <description><![CDATA[The LV surface with cell data SegmentId: the segment supplying the myocardium behind each face.]]></description>
    </geometry>
    <geometry type="model" fileExtensions=".vtp">
      <name>atRisk</name>
      <label>Myocardium at risk</label>
      <longflag>atRisk</longflag>
      <channel>output</channel>
      <description><![CDATA[The LV surface with cell data AtRisk: 1 where the myocardium behind the face lies downstream of an obstruction point, 0 elsewhere; and SegmentId.]]></description>
    </geometry>
    <table fileExtensions=".tsv">
      <name>segmentTable</name>
      <label>Segment table</label>
      <longflag>segmentTable</longflag>
      <channel>output</channel>
      <description><![CDATA[A row per segment: SegmentId, ArteryId, ParentSegmentId, Length_mm, MeanRadius_mm, ArteryVolume_mm3, ArteryArea_mm2 and, with an LV, TerritoryVolume_mm3 and TerritoryFraction (the columns of medialabc run's segments.tsv).]]></description>
    </table>
  </parameters>
  <parameters>
    <label>Results</label>
    <description><![CDATA[The myocardium at risk downstream of the obstruction points.]]></description>
    <double>
      <name>atRiskVolumeMl</name>
      <label>Myocardium at risk (mL)</label>
      <channel>output</channel>
      <default>0</default>
      <description><![CDATA[Volume of the LV myocardium downstream of the obstruction points, mL; 0 without obstruction points.]]></description>
    </double>
    <double>
      <name>atRiskFraction</name>
      <label>Fraction of the LV at risk</label>
      <channel>output</channel>
      <default>0</default>
      <description><![CDATA[The myocardium at risk over the LV volume, 0 to 1.]]></description>
    </double>
    <boolean>
      <name>bifurcationLesion</name>
      <label>Bifurcation lesion</label>
      <channel>output</channel>
      <default>false</default>
      <description><![CDATA[Whether an obstruction point lies within max(2 mm, the vessel's radius) of a branch point, along the axis.]]></description>
    </boolean>
    <double>
      <name>atRiskWithSideBranchMl</name>
      <label>At risk with the side branch (mL)</label>
      <channel>output</channel>
      <default>0</default>
      <description><![CDATA[For the first obstruction point that is a bifurcation lesion: the myocardium at risk if the lesion also blocks the branch point's side branches, mL; 0 when none is.]]></description>
    </double>
    <double>
      <name>atRiskWithoutSideBranchMl</name>
      <label>At risk without the side branch (mL)</label>
      <channel>output</channel>
      <default>0</default>
      <description><![CDATA[For the same obstruction point: the myocardium at risk if the lesion spares the side branches, mL; 0 when none is a bifurcation lesion.]]></description>
    </double>
    <double>
      <name>lvVolumeMl</name>
      <label>LV volume (mL)</label>
      <channel>output</channel>
      <default>0</default>
      <description><![CDATA[Volume of the LV myocardium model, mL; 0 without an LV.]]></description>
    </double>
  </parameters>
</executable>
