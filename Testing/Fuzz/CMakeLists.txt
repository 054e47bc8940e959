# SPDX-License-Identifier: AGPL-3.0-or-later
# libFuzzer targets for the file readers (meshes, labelmaps, truth JSON, saved results, MRML scenes): a standalone clang project (Testing/Fuzz/run.sh builds it),
# never part of the main GCC build. It compiles only the Logic sources the readers and `check` need.
cmake_minimum_required(VERSION 3.20)
project(MedialABCFuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzzers need clang: CC=clang CXX=clang++ cmake -S Testing/Fuzz -B build-fuzz")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(SANITIZERS address,undefined)
add_compile_options(-Wall -Wextra -O1 -g -fno-omit-frame-pointer -fno-sanitize-recover=all
                    -fsanitize=fuzzer-no-link,${SANITIZERS})

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(MPI COMPONENTS C) # Debian's VTK links VTK::mpi to MPI::MPI_C
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms FiltersCore FiltersGeneral IOGeometry IOImage
             IOLegacy IOPLY IOXML IOXMLParser)
# The labelmap reader's NRRD and MetaImage (and the seeds' writers); the decimation of labelmap surfaces.
find_package(ITK 5 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIOMeta ITKIONIFTI)
find_package(OpenMesh REQUIRED CONFIG)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
# The readers and what they call; the scene reader needs the result writer, hence the whole core.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${ROOT}/Logic/Core/*.cxx)
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${ROOT}/Logic/IO/*.cxx) # one reader per mesh format and their helpers
list(FILTER IO_SOURCES EXCLUDE REGEX "/Labelmap[^/]*\\.cxx$") # in FuzzLabelmap below, the one library that needs ITK
file(GLOB MRML_SOURCES CONFIGURE_DEPENDS ${ROOT}/MRML/*.cxx) # the parameter node, the scene and its storages
add_library(FuzzLogic STATIC
  ${CORE_SOURCES}
  ${IO_SOURCES}
  ${ROOT}/Logic/InputLimits.cxx
  ${ROOT}/Logic/MedialABCIO.cxx
  ${ROOT}/Logic/ResultReader.cxx
  ${ROOT}/Logic/ResultWriter.cxx
  ${MRML_SOURCES}
  ${ROOT}/Phantom/PhantomTruth.cxx
)
target_include_directories(FuzzLogic PUBLIC ${ROOT}/Logic ${ROOT}/Logic/IO ${ROOT}/Logic/Core ${ROOT}/MRML ${ROOT}/Phantom)
target_include_directories(FuzzLogic SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
target_compile_definitions(FuzzLogic PRIVATE TETLIBRARY)
target_link_libraries(FuzzLogic PUBLIC CGAL::CGAL Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
                      ${VTK_LIBRARIES} PRIVATE ${TETGEN_LIBRARY})

# The labelmap reader and the surfaces made from labelmaps (ITK and OpenMesh are not instrumented).
add_library(FuzzLabelmap STATIC ${ROOT}/Logic/IO/LabelmapReader.cxx ${ROOT}/Logic/LabelmapSurface.cxx)
target_link_libraries(FuzzLabelmap PUBLIC FuzzLogic ${ITK_LIBRARIES} PRIVATE OpenMeshCore OpenMeshTools)
target_include_directories(FuzzLabelmap SYSTEM PUBLIC ${ITK_INCLUDE_DIRS})
target_compile_options(FuzzLabelmap PUBLIC -include ${CMAKE_CURRENT_SOURCE_DIR}/ItkUnderClang.h) # see its header

foreach(target FuzzMeshReader FuzzLabelmapReader FuzzTruthReader FuzzSavedResult FuzzSceneReader)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE FuzzLogic)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,${SANITIZERS})
endforeach()
target_link_libraries(FuzzLabelmapReader PRIVATE FuzzLabelmap)
