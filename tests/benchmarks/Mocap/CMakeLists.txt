# px-bench-mocap: C3D parse timings of our reader (medians over repeats, peak RSS) and the
# synthetic large trial written by our writer; bench_c3d.py runs it side by side with ezc3d and
# py-c3d. Never registered with ctest.
add_executable(px-bench-mocap pxBenchMocap.cxx)
target_link_libraries(px-bench-mocap PRIVATE Parallax::Mocap Parallax::Core VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel)
