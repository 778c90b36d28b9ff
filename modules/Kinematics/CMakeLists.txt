vtk_module_add_module(Parallax::Kinematics
  CLASSES
    vtkPxSegmentAxesSource
  SOURCES
    pxBlobDetection.cxx
    pxCamera.cxx
    pxCameraCalibration.cxx
    pxCardanAngles.cxx
    pxDltCalibration.cxx
    pxGapFilling.cxx
    pxMarkerMatching.cxx
    pxMarkerTracker.cxx
    pxRigidFit.cxx
    pxSegmentDefinition.cxx
    pxSegmentFitter.cxx
    pxSyntheticRig.cxx
    pxTriangulation.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxBlobDetection.h
    pxCamera.h
    pxCameraCalibration.h
    pxCardanAngles.h
    pxDltCalibration.h
    pxGapFilling.h
    pxMarkerMatching.h
    pxMarkerTracker.h
    pxRigidFit.h
    pxSegmentDefinition.h
    pxSegmentFitter.h
    pxSyntheticRig.h
    pxTriangulation.h)

# Eigen, OpenCV and nlohmann-json stay inside the .cxx files (no third-party type in a header).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
vtk_module_link(Parallax::Kinematics PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
# GCC 12 reports false maybe-uninitialized warnings inside Eigen's inlined JacobiSVD.
set_source_files_properties(pxRigidFit.cxx pxTriangulation.cxx pxDltCalibration.cxx PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")
