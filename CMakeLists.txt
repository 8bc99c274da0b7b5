cmake_minimum_required(VERSION 3.16)
project(placard_discovery)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The virtual environment with the PyPI packages (torch, mujoco, pytesseract);
# tools/setup.sh makes it and passes -DPYTHON_EXECUTABLE=<venv>/bin/python3.
set(PD_VENV "${CMAKE_CURRENT_SOURCE_DIR}/.venv" CACHE PATH "virtual environment put first by the env-hook")

find_package(catkin REQUIRED COMPONENTS
  message_generation std_msgs geometry_msgs sensor_msgs nav_msgs map_msgs
  visualization_msgs actionlib_msgs move_base_msgs)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
find_package(pybind11 CONFIG REQUIRED)

catkin_python_setup()

add_message_files(FILES
  PlacardDetection.msg PlacardDetectionArray.msg Placard.msg PlacardArray.msg
  ExplorationStatus.msg)
add_service_files(FILES
  InterruptExploration.srv ScanPlacard.srv FindPlacard.srv BoundingBoxQuery.srv)
add_action_files(FILES GoToPlacard.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs actionlib_msgs)

catkin_add_env_hooks(50.placard_discovery_venv SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES placard_discovery_core
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs nav_msgs map_msgs
                 visualization_msgs actionlib_msgs move_base_msgs)

# ---------------------------------------------------------------------------
# C++ core: no ROS in it. One algorithm per source file in src/core/.
file(GLOB PD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp)
add_library(placard_discovery_core ${PD_CORE_SOURCES})
target_include_directories(placard_discovery_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${EIGEN3_INCLUDE_DIR} ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(placard_discovery_core PUBLIC ${OCTOMAP_LIBRARIES} ${OpenCV_LIBS})
target_compile_options(placard_discovery_core PRIVATE -O3)

# pybind11 module placard_discovery._core: every src/bindings/*.cpp registers its
# part with PD_BINDING(name) (see src/bindings/registry.hpp), so adding a binding
# never touches a shared file.
file(GLOB PD_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/bindings/*.cpp)
pybind11_add_module(_core ${PD_BINDING_SOURCES})
target_link_libraries(_core PRIVATE placard_discovery_core)
set_target_properties(_core PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

# ---------------------------------------------------------------------------
# Executables: rospy nodes and the placard-discovery command (no .py suffix).
file(GLOB PD_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
catkin_install_python(PROGRAMS ${PD_SCRIPTS} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/placard-discovery DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})

install(TARGETS placard_discovery_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS _core LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(DIRECTORY include/placard_discovery/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
foreach(dir launch config worlds models bench)
  install(DIRECTORY ${dir}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/${dir})
endforeach()

# ---------------------------------------------------------------------------
# Tests: gtest per test/gtest/test_*.cpp, pytest per test/python/test_*.py,
# rostest per test/rostest/*.test. `make test` gates on catkin_test_results.
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)

  file(GLOB PD_GTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/gtest/test_*.cpp)
  foreach(src ${PD_GTESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} placard_discovery_core gtest_main)
  endforeach()

  # Debian has no python3-nose, so catkin_add_nosetests would be skipped silently;
  # run pytest through catkin's run_tests machinery instead (junit xml per file).
  find_program(PD_PYTEST NAMES pytest-3 pytest REQUIRED)
  file(GLOB PD_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/python/test_*.py)
  set(pd_results ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME})
  foreach(src ${PD_PYTESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_run_tests_target("pytest" ${name} "pytest-${name}.xml"
      COMMAND "${CMAKE_COMMAND} -E make_directory ${pd_results}"
              "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${src} --junitxml=${pd_results}/pytest-${name}.xml"
      DEPENDENCIES _core ${PROJECT_NAME}_generate_messages
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endforeach()

  file(GLOB PD_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/rostest/*.test)
  foreach(t ${PD_ROSTESTS})
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${t})
    add_rostest(${rel} DEPENDENCIES _core ${PROJECT_NAME}_generate_messages)
  endforeach()
endif()
