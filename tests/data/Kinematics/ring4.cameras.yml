%YAML:1.0
---
cameras:
   -
      name: cam0
      image_width: 1280
      image_height: 1024
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1400., 0., 6.3950000000000000e+02, 0., 1400.,
             5.1150000000000000e+02, 0., 0., 1. ]
      distortion_coefficients: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ -1.2000000000000000e-01, 5.0000000000000003e-02,
             5.0000000000000001e-04, -2.9999999999999997e-04, 0. ]
      rotation: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 0., 1., 0., 3.1622776601683794e-01, 0.,
             -9.4868329805051377e-01, -9.4868329805051377e-01, 0.,
             -3.1622776601683794e-01 ]
      translation: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.4868329805051360e+02, 3.4785054261852169e+03 ]
   -
      name: cam1
      image_width: 1280
      image_height: 1024
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1400., 0., 6.3950000000000000e+02, 0., 1400.,
             5.1150000000000000e+02, 0., 0., 1. ]
      distortion_coefficients: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ -1.2000000000000000e-01, 5.0000000000000003e-02,
             5.0000000000000001e-04, -2.9999999999999997e-04, 0. ]
      rotation: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ -1., 6.1232339957367660e-17, 0., 1.9363366072701937e-17,
             3.1622776601683794e-01, -9.4868329805051377e-01,
             -5.8090098218105807e-17, -9.4868329805051377e-01,
             -3.1622776601683794e-01 ]
      translation: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.4868329805051360e+02, 3.4785054261852169e+03 ]
   -
      name: cam2
      image_width: 1280
      image_height: 1024
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1400., 0., 6.3950000000000000e+02, 0., 1400.,
             5.1150000000000000e+02, 0., 0., 1. ]
      distortion_coefficients: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ -1.2000000000000000e-01, 5.0000000000000003e-02,
             5.0000000000000001e-04, -2.9999999999999997e-04, 0. ]
      rotation: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ -1.2246467991473532e-16, -1., 0.,
             -3.1622776601683794e-01, 3.8726732145403873e-17,
             -9.4868329805051377e-01, 9.4868329805051377e-01,
             -1.1618019643621161e-16, -3.1622776601683794e-01 ]
      translation: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.4868329805051360e+02, 3.4785054261852169e+03 ]
   -
      name: cam3
      image_width: 1280
      image_height: 1024
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1400., 0., 6.3950000000000000e+02, 0., 1400.,
             5.1150000000000000e+02, 0., 0., 1. ]
      distortion_coefficients: !!opencv-matrix
         rows: 1
         cols: 5
         dt: d
         data: [ -1.2000000000000000e-01, 5.0000000000000003e-02,
             5.0000000000000001e-04, -2.9999999999999997e-04, 0. ]
      rotation: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 1., -1.8369701987210294e-16, 0.,
             -5.8090098218105794e-17, -3.1622776601683794e-01,
             -9.4868329805051377e-01, 1.7427029465431740e-16,
             9.4868329805051377e-01, -3.1622776601683794e-01 ]
      translation: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.4868329805051360e+02, 3.4785054261852169e+03 ]
