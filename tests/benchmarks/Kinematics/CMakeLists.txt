# px-bench-kinematics: segment fitting and triangulation throughput (Google Benchmark); the
# scipy peer is bench_fit_peer.py, run side by side by bench_kinematics.sh. Never a ctest.
add_executable(px-bench-kinematics pxBenchKinematics.cxx)
target_link_libraries(px-bench-kinematics PRIVATE Parallax::Kinematics Parallax::Core
  benchmark::benchmark)
