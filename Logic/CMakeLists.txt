# SPDX-License-Identifier: AGPL-3.0-or-later
# The Medial-ABC core: plain C++17 on CGAL, TetGen and Eigen, one pipeline stage per file, no VTK.
add_library(MedialABCCore STATIC
  Core/AdjacencyGraph.cxx
  Core/AhaSegments.cxx
  Core/ArteryPipeline.cxx
  Core/ArterySegmentation.cxx
  Core/AxisSegmentation.cxx
  Core/BackwardTree.cxx
  Core/BifurcationLesion.cxx
  Core/CycleCuts.cxx
  Core/LoopRecut.cxx
  Core/DelaunayLV.cxx
  Core/ForwardTree.cxx
  Core/HairShaving.cxx
  Core/HeartPipeline.cxx
  Core/JunctionPlacement.cxx
  Core/MergedLumenTrace.cxx
  Core/LVSegmentation.cxx
  Core/NearestUpdate.cxx
  Core/NodeLocator.cxx
  Core/Propagation.cxx
  Core/Territories.cxx
  Core/LogNormalFit.cxx
  Core/MeshCheck.cxx
  Core/MeshRepair.cxx
  Core/OutrageousRemoval.cxx
  Core/ProcessAllocator.cxx
  Core/Recentering.cxx
  Core/SpatialOrder.cxx
  Core/SpurPruning.cxx
  Core/Straightening.cxx
  Core/SurfaceQuery.cxx
  Core/TetWalk.cxx
  Core/Tetrahedralization.cxx
  Core/TreeUtils.cxx
)
target_include_directories(MedialABCCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Core)
target_include_directories(MedialABCCore SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
target_compile_definitions(MedialABCCore PRIVATE TETLIBRARY)
target_link_libraries(MedialABCCore PUBLIC CGAL::CGAL Eigen3::Eigen Threads::Threads PRIVATE ${TETGEN_LIBRARY})
set_target_properties(MedialABCCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The IO helpers below both the logic and the MRML layer: the XML guards VTK's XML readers run behind
# (XmlGuard, with ReaderSupport's ReadPrefix), QuietVtkWarnings and the SPACE-tagged XML writers
# (TaggedWriter). Callers outside Logic/ include them by name from Logic/IO.
add_library(MedialABCIOBase STATIC
  IO/QuietVtkWarnings.cxx
  IO/ReaderSupport.cxx
  IO/TaggedWriter.cxx
  IO/XmlGuard.cxx
)
target_include_directories(MedialABCIOBase PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/IO PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCIOBase PUBLIC MedialABCCore ${VTK_LIBRARIES})
set_target_properties(MedialABCIOBase PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The VTK-facing logic: mesh reading (MedialABCIO, one reader per format in IO/), labelmaps (IO/LabelmapReader:
# NIfTI with VTK, NRRD and MetaImage with ITK) and their surfaces (LabelmapSurface), result files, the vtkObject facade,
# and what reads and writes MRML for the pipeline (the node adapters, the scene folder I/O); above the MRML layer.
add_library(vtkSlicerMedialABCModuleLogic STATIC
  IO/Frame.cxx
  IO/FromPolyData.cxx
  IO/LabelmapReader.cxx
  IO/LegacyVtkReader.cxx
  IO/NumberStream.cxx
  IO/ObjReader.cxx
  IO/OffReader.cxx
  IO/PlyReader.cxx
  IO/StlReader.cxx
  IO/VtpReader.cxx
  AhaReport.cxx
  InputLimits.cxx
  LabelmapOstium.cxx
  LabelmapSurface.cxx
  SensitivitySweep.cxx
  MedialABCIO.cxx
  OutputFolder.cxx
  ProgressRelay.cxx
  ResultReader.cxx
  ResultWriter.cxx
  vtkMRMLMedialABCNodeAdapters.cxx
  vtkMRMLMedialABCSceneIO.cxx
  vtkSlicerMedialABCLogic.cxx
  vtkSlicerMedialABCLogicInternals.h
  vtkSlicerMedialABCLogicQuery.cxx
  vtkSlicerMedialABCLogicResults.cxx
)
target_include_directories(vtkSlicerMedialABCModuleLogic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtkSlicerMedialABCModuleLogic PUBLIC vtkSlicerMedialABCModuleMRML MedialABCIOBase MedialABCCore ${VTK_LIBRARIES} nlohmann_json::nlohmann_json
                      PRIVATE ${ITK_LIBRARIES} OpenMeshCore OpenMeshTools)
target_include_directories(vtkSlicerMedialABCModuleLogic SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
set_target_properties(vtkSlicerMedialABCModuleLogic PROPERTIES POSITION_INDEPENDENT_CODE ON)
