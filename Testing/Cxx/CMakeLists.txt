# SPDX-License-Identifier: AGPL-3.0-or-later
include(GoogleTest)

add_library(MedialABCTestMeshes STATIC TestMeshes.cxx)
target_include_directories(MedialABCTestMeshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCTestMeshes PUBLIC vtkSlicerMedialABCModuleLogic)

add_executable(MedialABCCoreTests TestAdjacencyGraph.cxx TestArterySegmentation.cxx TestAxisSegmentation.cxx TestBackwardTree.cxx TestBifurcationLesion.cxx TestCycleCuts.cxx TestDelaunayLV.cxx TestForwardTree.cxx TestHairShaving.cxx TestJunctionPlacement.cxx TestLVSegmentation.cxx TestLogNormalFit.cxx TestLoopRecut.cxx TestMedialAxis.cxx TestMergedLumenTrace.cxx TestMeshCheck.cxx TestMeshFiles.cxx TestMeshRepair.cxx TestNodeLocator.cxx TestOutputFolder.cxx TestOutrageousRemoval.cxx TestProcessAllocator.cxx TestPropagation.cxx TestRecentering.cxx TestSpurPruning.cxx TestStraightening.cxx TestTetWalk.cxx TestTetrahedralization.cxx)
target_sources(MedialABCCoreTests PRIVATE TestOffReader.cxx) # the OFF reader, Logic/IO/OffReader
target_link_libraries(MedialABCCoreTests PRIVATE MedialABCTestMeshes GTest::gtest_main)
gtest_discover_tests(MedialABCCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx")

# Labelmaps to surfaces: an asymmetric shape on oblique, anisotropic grids in every labelmap format.
find_package(ZLIB REQUIRED)
add_executable(MedialABCLabelmapTests TestLabelmap.cxx TestLabelmapOstium.cxx)
target_link_libraries(MedialABCLabelmapTests PRIVATE vtkSlicerMedialABCModuleLogic ZLIB::ZLIB GTest::gtest_main)
gtest_discover_tests(MedialABCLabelmapTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx")

# Phantom accuracy: the fixture makes the phantoms once, the tests read them. --force: the build tree's
# phantom folders are the tests' own, made again on every run (and by builds before the phantom tool
# wrote MedialABC's output marker).
set(PHANTOM_DIR ${CMAKE_BINARY_DIR}/Testing/phantoms)
foreach(seed 1 2 3)
  add_test(NAME phantom.make.seed${seed}
           COMMAND medialabc-phantom --force --seed ${seed} --out ${PHANTOM_DIR}/seed${seed})
  set_tests_properties(phantom.make.seed${seed} PROPERTIES FIXTURES_SETUP phantoms LABELS "phantom")
endforeach()
foreach(defect loop holes noise)
  if(defect STREQUAL "loop")
    set(flags --loop)
  elseif(defect STREQUAL "holes")
    set(flags --holes 3)
  else()
    set(flags --noise 0.05)
  endif()
  add_test(NAME phantom.make.seed1-${defect}
           COMMAND medialabc-phantom --force --seed 1 ${flags} --out ${PHANTOM_DIR}/seed1-${defect})
  set_tests_properties(phantom.make.seed1-${defect} PROPERTIES FIXTURES_SETUP phantoms LABELS "phantom")
endforeach()
# Varied anatomy (side branches at 15-70 degrees, pairs, Murray's law): seeds 1-10 here (README, issue 13:
# which checks run on which), 1-60 measured by scripts/bifurcation_accuracy.py; seed 23 too, whose AM1b lost
# its take-off to AM1's re-routed continuation until `junction` took the node on the new route, and seeds 30
# and 47 (TestTerritories.cxx, AllChecksPhantoms), 27, 65, 136, 142, 143, 153, 180, 184, 185, 272, 287 and 307 (TerritoryAtRisk) and 120
# (TerritoryLoop: a handle).
foreach(seed 1 2 3 4 5 6 7 8 9 10 23 27 30 47 65 120 136 142 143 153 180 184 185 272 287 307)
  add_test(NAME phantom.make.varied-seed${seed}
           COMMAND medialabc-phantom --force --seed ${seed} --anatomy varied --out ${PHANTOM_DIR}/varied-seed${seed})
  set_tests_properties(phantom.make.varied-seed${seed} PROPERTIES FIXTURES_SETUP phantoms LABELS "phantom")
endforeach()
# Issue 13, the same tree at any mesh density. add_remeshed(PHANTOM F...): the phantom's arteries remeshed
# isotropically (CGAL, medialabc-remesh --density F: the mean edge over sqrt(F)) beside the originals
# (lca-densityF.stl, ...), part of the fixture `phantoms`, after the phantom it remeshes.
function(add_remeshed phantom)
  foreach(artery lca rca)
    foreach(density ${ARGN})
      set(name phantom.remesh.${phantom}-${artery}-density${density})
      add_test(NAME ${name}
               COMMAND medialabc-remesh ${PHANTOM_DIR}/${phantom}/${artery}.stl
                       ${PHANTOM_DIR}/${phantom}/${artery}-density${density}.stl --density ${density} --force)
      set_tests_properties(${name} PROPERTIES DEPENDS phantom.make.${phantom} FIXTURES_SETUP phantoms LABELS "phantom")
    endforeach()
  endforeach()
endfunction()
# Classic and varied seed 1 at 2 and 4 (1.3-1.5x and 2.6-3.1x the faces). Half their density is no test:
# the remeshing's 1 mm edges cut through the 0.5 mm tips (README).
foreach(phantom seed1 varied-seed1)
  add_remeshed(${phantom} 2 4)
endforeach()
# Varied seeds 1 and 5 made at 24000 faces per artery (a mean edge of about 0.52 mm, as from 0.5 mm CT
# voxels) and remeshed at 0.5, 2 and 4 (8.6k to 78k faces); seed 5's LCA at 2 kept a groove at its D3
# until the `junction` stage dropped it.
foreach(seed 1 5)
  set(fine varied-seed${seed}-faces24000)
  add_test(NAME phantom.make.${fine}
           COMMAND medialabc-phantom --force --seed ${seed} --anatomy varied --artery-faces 24000 --out ${PHANTOM_DIR}/${fine})
  set_tests_properties(phantom.make.${fine} PROPERTIES FIXTURES_SETUP phantoms LABELS "phantom")
  add_remeshed(${fine} 0.5 2 4)
endforeach()
# Varied seed 6 at 24000 faces as made: its RCA's AM1b (19 degrees) lost its take-off when AM1's re-routed
# continuation had taken the parent's node there, 14 mm up from AM1b's branch point (the search for the
# node on the new route reached 12 mm).
add_test(NAME phantom.make.varied-seed6-faces24000
         COMMAND medialabc-phantom --force --seed 6 --anatomy varied --artery-faces 24000 --out ${PHANTOM_DIR}/varied-seed6-faces24000)
set_tests_properties(phantom.make.varied-seed6-faces24000 PROPERTIES FIXTURES_SETUP phantoms LABELS "phantom")
# Quadric decimation left varied seed 7's RCA at 24000 faces with a non-manifold edge and a hole; the
# generator now falls back to topology-preserving decimation, and --verify checks the result.
add_test(NAME phantom.verify.varied-seed7-faces24000
         COMMAND medialabc-phantom --force --seed 7 --anatomy varied --artery-faces 24000 --verify
                 --out ${PHANTOM_DIR}/varied-seed7-faces24000)
set_tests_properties(phantom.verify.varied-seed7-faces24000 PROPERTIES LABELS "phantom")
add_executable(MedialABCPhantomTests TestPhantom.cxx)
target_link_libraries(MedialABCPhantomTests PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantom GTest::gtest_main)
gtest_discover_tests(MedialABCPhantomTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "phantom" FIXTURES_REQUIRED phantoms ENVIRONMENT "MEDIALABC_PHANTOM_DIR=${PHANTOM_DIR}")

# Issue 16: phantoms written as labelmaps by medialabc-phantom (labels LCA 1, RCA 2, LV 3, aorta 4) in
# every format, on oblique, anisotropic grids; the pipeline run from their labels, rooted at the aorta.
set(LABELMAP_FILES --labelmap seg.nii.gz --labelmap seg.nrrd --labelmap seg.seg.nrrd --labelmap seg.mha)
foreach(spec "seed1|--seed 1 --voxel 0.4 --oblique 25"
             "seed2|--seed 2 --voxel 0.35,0.45,0.5 --oblique -20"
             "seed4|--seed 4 --voxel 0.5,0.4,0.3 --oblique 28"
             "varied3|--seed 3 --anatomy varied --voxel 0.3,0.3,0.45 --oblique 22")
  string(REPLACE "|" ";" spec "${spec}")
  list(GET spec 0 name)
  list(GET spec 1 flags)
  separate_arguments(flags)
  add_test(NAME phantom.labelmap.${name}
           COMMAND medialabc-phantom --force ${flags} ${LABELMAP_FILES} --out ${PHANTOM_DIR}/labelmap-${name})
  set_tests_properties(phantom.labelmap.${name} PROPERTIES FIXTURES_SETUP labelmap_phantoms LABELS "phantom")
endforeach()
add_executable(MedialABCLabelmapPhantomTests TestLabelmapPhantom.cxx)
target_link_libraries(MedialABCLabelmapPhantomTests PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantomTruth
                      GTest::gtest_main)
gtest_discover_tests(MedialABCLabelmapPhantomTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "phantom" FIXTURES_REQUIRED labelmap_phantoms ENVIRONMENT "MEDIALABC_PHANTOM_DIR=${PHANTOM_DIR}")

# Real meshes from ../shared/data (the tests skip with a message where the folder is absent).
add_executable(MedialABCRealMeshTests TestRealMeshes.cxx)
target_link_libraries(MedialABCRealMeshTests PRIVATE vtkSlicerMedialABCModuleLogic GTest::gtest_main)
target_compile_definitions(MedialABCRealMeshTests PRIVATE
  MEDIALABC_DEFAULT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(MedialABCRealMeshTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "real")

# The command line: contract and bad input.
add_test(NAME cli.contract_and_bad_input
         COMMAND bash ${PROJECT_SOURCE_DIR}/Testing/CLI/cli_tests.sh ${CMAKE_BINARY_DIR}/bin
                 ${PHANTOM_DIR}/seed1 ${CMAKE_BINARY_DIR}/Testing/cli)
set_tests_properties(cli.contract_and_bad_input PROPERTIES FIXTURES_REQUIRED phantoms LABELS "cli")
add_test(NAME cli.hostile_user
         COMMAND bash ${PROJECT_SOURCE_DIR}/Testing/CLI/cli_hostile_tests.sh ${CMAKE_BINARY_DIR}/bin
                 ${PHANTOM_DIR}/seed1 ${CMAKE_BINARY_DIR}/Testing/cli-hostile)
set_tests_properties(cli.hostile_user PROPERTIES FIXTURES_REQUIRED phantoms LABELS "cli")
add_test(NAME cli.labelmap_mesh
         COMMAND bash ${PROJECT_SOURCE_DIR}/Testing/CLI/cli_labelmap_tests.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_BINARY_DIR}/Testing/cli-labelmap)
set_tests_properties(cli.labelmap_mesh PROPERTIES LABELS "cli")

# Inputs the fuzzers found crashing a reader, each now refused with one clear line.
add_test(NAME fuzz.regressions
         COMMAND bash ${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(fuzz.regressions PROPERTIES LABELS "cli")

# Territories and queries on the phantoms.
add_executable(MedialABCTerritoryTests TestTerritories.cxx)
target_link_libraries(MedialABCTerritoryTests PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantom GTest::gtest_main)
gtest_discover_tests(MedialABCTerritoryTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "phantom" FIXTURES_REQUIRED phantoms ENVIRONMENT "MEDIALABC_PHANTOM_DIR=${PHANTOM_DIR}")

# The MRML layer: parameter node round trip, the Slicer scene folder on the phantom.
add_executable(MedialABCMRMLTests TestMRML.cxx)
target_link_libraries(MedialABCMRMLTests PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantom GTest::gtest_main)
gtest_discover_tests(MedialABCMRMLTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "mrml" FIXTURES_REQUIRED phantoms ENVIRONMENT "MEDIALABC_PHANTOM_DIR=${PHANTOM_DIR}")

# The MRML storages one by one (Scene.mrml, models, markups, tables, colour tables) on hand-made nodes.
add_executable(MedialABCMRMLStorageTests TestMRMLStorage.cxx)
target_link_libraries(MedialABCMRMLStorageTests PRIVATE vtkSlicerMedialABCModuleMRML GTest::gtest_main)
gtest_discover_tests(MedialABCMRMLStorageTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "mrml")

# The scene folder as 3D Slicer 5 reads it (Scene.mrml, every referenced file, .mrk.json against
# Slicer's schema), written by `medialabc run --scene` and by a continuation with --from-scene.
add_test(NAME mrml.scene.make
         COMMAND bash ${PROJECT_SOURCE_DIR}/Testing/MRML/make_scene.sh ${CMAKE_BINARY_DIR}/bin ${PHANTOM_DIR}/seed1
                 ${CMAKE_BINARY_DIR}/Testing/mrml)
set_tests_properties(mrml.scene.make PROPERTIES FIXTURES_SETUP mrml_scene FIXTURES_REQUIRED phantoms LABELS "mrml")
add_test(NAME mrml.scene.slicer_formats
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/Testing/MRML/validate_scene.py
                 ${CMAKE_BINARY_DIR}/Testing/mrml/scene ${CMAKE_BINARY_DIR}/Testing/mrml/continued)
set_tests_properties(mrml.scene.slicer_formats PROPERTIES FIXTURES_REQUIRED mrml_scene LABELS "mrml")

# The vtkObject facade against the core, its stage cache and its bad-input contract.
add_executable(MedialABCLogicFacadeTests TestLogicFacade.cxx)
target_link_libraries(MedialABCLogicFacadeTests PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantom GTest::gtest_main)
target_sources(MedialABCLogicFacadeTests PRIVATE TestProgressRelay.cxx TestSensitivitySweep.cxx) # Logic/ProgressRelay, Logic/SensitivitySweep
gtest_discover_tests(MedialABCLogicFacadeTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "phantom" FIXTURES_REQUIRED phantoms ENVIRONMENT "MEDIALABC_PHANTOM_DIR=${PHANTOM_DIR}")

# The AHA 17-segment model: hand-made LVs with a known frame, then the phantoms' LVs and LADs.
add_executable(MedialABCAhaTests TestAhaSegments.cxx)
target_link_libraries(MedialABCAhaTests PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantom GTest::gtest_main)
gtest_discover_tests(MedialABCAhaTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "phantom" FIXTURES_REQUIRED phantoms ENVIRONMENT "MEDIALABC_PHANTOM_DIR=${PHANTOM_DIR}")

# `medialabc report`: the AHA table, bullseye.png and report.pdf, with and without an X display.
add_test(NAME cli.report
         COMMAND bash ${PROJECT_SOURCE_DIR}/Testing/CLI/cli_report_tests.sh ${CMAKE_BINARY_DIR}/bin
                 ${PHANTOM_DIR}/seed1 ${CMAKE_BINARY_DIR}/Testing/cli-report)
set_tests_properties(cli.report PROPERTIES FIXTURES_REQUIRED phantoms LABELS "cli")

# Report/Bullseye: the hit test against the painted bull's-eye (QtGui on the offscreen platform).
if(TARGET MedialABCReport)
  add_executable(MedialABCReportTests TestBullseye.cxx)
  target_link_libraries(MedialABCReportTests PRIVATE MedialABCReport GTest::gtest_main)
  gtest_discover_tests(MedialABCReportTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx"
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
