# px-bench-acoustics: binaural rendering of moving sources, CTC design and processing, against
# in-process peers (direct FIR convolution, per-source inverse FFTs). Never run by ctest.
find_package(benchmark REQUIRED CONFIG)
add_executable(px-bench-acoustics pxBenchAcoustics.cxx)
target_link_libraries(px-bench-acoustics PRIVATE Parallax::Acoustics Parallax::Core
  benchmark::benchmark)
target_compile_definitions(px-bench-acoustics PRIVATE
  PARALLAX_KEMAR_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")
