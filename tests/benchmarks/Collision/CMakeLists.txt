# px-bench-collision: Parallax::Collision side by side with FCL 0.7 (libfcl-dev) and
# Bullet 3.24 (libbullet-dev) in one run. Not a test: run it by hand (docs/benchmarks/Collision.md).
find_package(fcl CONFIG QUIET)
find_path(PARALLAX_BULLET_INCLUDE_DIR btBulletCollisionCommon.h PATH_SUFFIXES bullet)
find_library(PARALLAX_BULLET_COLLISION BulletCollision)
find_library(PARALLAX_BULLET_LINEARMATH LinearMath)
if(NOT fcl_FOUND OR NOT PARALLAX_BULLET_INCLUDE_DIR OR NOT PARALLAX_BULLET_COLLISION)
  message(STATUS "px-bench-collision: FCL or Bullet not found, benchmark not built")
  return()
endif()
add_executable(px-bench-collision pxBenchCollision.cxx)
target_link_libraries(px-bench-collision PRIVATE Parallax::Collision Parallax::Core fcl
  ${PARALLAX_BULLET_COLLISION} ${PARALLAX_BULLET_LINEARMATH})
target_include_directories(px-bench-collision SYSTEM PRIVATE "${PARALLAX_BULLET_INCLUDE_DIR}")
# The helpers shared with the unit tests (FCL's pose generator, median, thread CPU clock).
target_include_directories(px-bench-collision PRIVATE "${CMAKE_SOURCE_DIR}/tests/unit/Collision")
target_compile_definitions(px-bench-collision PRIVATE
  PARALLAX_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
# FCL's and Eigen's headers warn under -Wall -Wextra with GCC 12.
target_compile_options(px-bench-collision PRIVATE -Wno-deprecated-copy -Wno-class-memaccess
  -Wno-maybe-uninitialized -Wno-shadow)
