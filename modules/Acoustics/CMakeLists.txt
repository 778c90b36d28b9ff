vtk_module_add_module(Parallax::Acoustics
  CLASSES
    vtkPxHrtfDirectionsSource
  SOURCES
    pxAudioOutput.cxx
    pxBinauralRenderer.cxx
    pxCrosstalkCanceller.cxx
    pxCrosstalkProcessor.cxx
    pxDelayLine.cxx
    pxDirectivity.cxx
    pxFft.cxx
    pxHeadTrackFile.cxx
    pxHeadTrial.cxx
    pxHrtfAnalysis.cxx
    pxHrtfLookup.cxx
    pxHrtfSet.cxx
    pxOfflineRenderer.cxx
    pxPartitionedConvolver.cxx
    pxSoundFile.cxx
    pxSoundScene.cxx
    pxSoundSourceRegistry.cxx
    pxSpectralKernels.cxx
    pxStreamingRenderer.cxx
    pxTrackedCrosstalk.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxAlignedVector.h
    pxAudioOutput.h
    pxBinauralRenderer.h
    pxCrosstalkCanceller.h
    pxCrosstalkProcessor.h
    pxDelayLine.h
    pxDirectivity.h
    pxFft.h
    pxHeadTrackFile.h
    pxHeadTrial.h
    pxHrtfAnalysis.h
    pxHrtfLookup.h
    pxHrtfSet.h
    pxOfflineRenderer.h
    pxPartitionedConvolver.h
    pxSoundFile.h
    pxSoundScene.h
    pxSoundSourceRegistry.h
    pxSpectralKernels.h
    pxStreamingRenderer.h
    pxTrackedCrosstalk.h
    pxTripleBuffer.h)

# libmysofa, FFTW (single precision), libsndfile, PortAudio, ALSA and JACK stay inside the .cxx files
# of this module.
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
find_path(PARALLAX_MYSOFA_INCLUDE_DIR mysofa.h REQUIRED)
find_library(PARALLAX_MYSOFA_LIBRARY NAMES mysofa REQUIRED)
find_path(PARALLAX_FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(PARALLAX_FFTW3F_LIBRARY NAMES fftw3f REQUIRED)
find_path(PARALLAX_SNDFILE_INCLUDE_DIR sndfile.h REQUIRED)
find_library(PARALLAX_SNDFILE_LIBRARY NAMES sndfile REQUIRED)
find_path(PARALLAX_PORTAUDIO_INCLUDE_DIR portaudio.h REQUIRED)
find_library(PARALLAX_PORTAUDIO_LIBRARY NAMES portaudio REQUIRED)
find_path(PARALLAX_ALSA_INCLUDE_DIR alsa/asoundlib.h REQUIRED)
find_library(PARALLAX_ALSA_LIBRARY NAMES asound REQUIRED)
find_path(PARALLAX_JACK_INCLUDE_DIR jack/jack.h REQUIRED)
find_library(PARALLAX_JACK_LIBRARY NAMES jack REQUIRED)
vtk_module_include(Parallax::Acoustics SYSTEM PRIVATE
  ${PARALLAX_MYSOFA_INCLUDE_DIR} ${PARALLAX_FFTW3_INCLUDE_DIR} ${PARALLAX_SNDFILE_INCLUDE_DIR}
  ${PARALLAX_PORTAUDIO_INCLUDE_DIR} ${PARALLAX_ALSA_INCLUDE_DIR} ${PARALLAX_JACK_INCLUDE_DIR})
vtk_module_link(Parallax::Acoustics PRIVATE
  ${PARALLAX_MYSOFA_LIBRARY} ${PARALLAX_FFTW3F_LIBRARY} ${PARALLAX_SNDFILE_LIBRARY}
  ${PARALLAX_PORTAUDIO_LIBRARY} ${PARALLAX_ALSA_LIBRARY} ${PARALLAX_JACK_LIBRARY}
  nlohmann_json::nlohmann_json)
vtk_module_definitions(Parallax::Acoustics PRIVATE
  PARALLAX_DEFAULT_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")
# The per-sample and per-bin loops of block processing: GCC's -O2 cost model leaves them
# scalar; -O3 vectorises them (about 1.5x on the binaural benchmark).
set_source_files_properties(pxBinauralRenderer.cxx pxPartitionedConvolver.cxx pxDelayLine.cxx
  pxSpectralKernels.cxx PROPERTIES COMPILE_OPTIONS "-O3")
