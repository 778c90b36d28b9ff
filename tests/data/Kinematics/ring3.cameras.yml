%YAML:1.0
---
cameras:
   -
      name: cam0
      image_width: 640
      image_height: 480
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 700., 0., 3.1950000000000000e+02, 0., 700.,
             2.3950000000000000e+02, 0., 0., 1. ]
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
      image_width: 640
      image_height: 480
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 700., 0., 3.1950000000000000e+02, 0., 700.,
             2.3950000000000000e+02, 0., 0., 1. ]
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
         data: [ -8.6602540378443871e-01, -4.9999999999999983e-01, 0.,
             -1.5811388300841892e-01, 2.7386127875258309e-01,
             -9.4868329805051377e-01, 4.7434164902525672e-01,
             -8.2158383625774922e-01, -3.1622776601683794e-01 ]
      translation: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.4868329805051371e+02, 3.4785054261852165e+03 ]
   -
      name: cam2
      image_width: 640
      image_height: 480
      camera_matrix: !!opencv-matrix
         rows: 3
         cols: 3
         dt: d
         data: [ 700., 0., 3.1950000000000000e+02, 0., 700.,
             2.3950000000000000e+02, 0., 0., 1. ]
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
         data: [ 8.6602540378443837e-01, -5.0000000000000044e-01, 0.,
             -1.5811388300841911e-01, -2.7386127875258298e-01,
             -9.4868329805051377e-01, 4.7434164902525733e-01,
             8.2158383625774889e-01, -3.1622776601683794e-01 ]
      translation: !!opencv-matrix
         rows: 3
         cols: 1
         dt: d
         data: [ 0., 9.4868329805051360e+02, 3.4785054261852174e+03 ]
