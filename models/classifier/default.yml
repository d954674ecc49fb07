%YAML:1.0
---
opencv_ml_rtrees:
   format: 3
   is_classifier: 1
   var_all: 233
   var_count: 232
   ord_var_count: 232
   cat_var_count: 1
   training_params:
      use_surrogates: 0
      max_categories: 10
      regression_accuracy: 0.
      max_depth: 12
      min_sample_count: 2
      cross_validation_folds: 0
      nactive_vars: 0
   global_var_idx: 1
   var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
       17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32,
       33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48,
       49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64,
       65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80,
       81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96,
       97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110,
       111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123,
       124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136,
       137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149,
       150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161, 162,
       163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175,
       176, 177, 178, 179, 180, 181, 182, 183, 184, 185, 186, 187, 188,
       189, 190, 191, 192, 193, 194, 195, 196, 197, 198, 199, 200, 201,
       202, 203, 204, 205, 206, 207, 208, 209, 210, 211, 212, 213, 214,
       215, 216, 217, 218, 219, 220, 221, 222, 223, 224, 225, 226, 227,
       228, 229, 230, 231 ]
   var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 ]
   cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0 ]
   class_labels: [ 0, 1, 2, 3, 4, 5 ]
   missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
   oob_error: 0.
   ntrees: 60
   trees:
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8288819580078125e+03,
                      le:7.2215318679809570e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:137, quality:5.9191955566406250e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.9762963867187500e+02,
                      le:4.8674315214157104e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.4835556030273438e+02,
                      le:9.5317995548248291e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:360., le:2.7881041169166565e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:188, quality:5.2622772216796875e+02,
                      le:1.1308562243357301e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.3791253662109375e+02,
                      le:9.7937303781509399e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:4.6480984497070312e+02,
                      le:6.3182187080383301e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4.2159774780273438e+02,
                      le:2.9574537277221680e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4.2341986083984375e+02,
                      le:7.5893551111221313e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:4.2530386352539062e+02,
                      le:6.8295761942863464e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:4.2722323608398438e+02,
                      le:1.1011308990418911e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:439., le:6.1583735048770905e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:3.0810403442382812e+02,
                      le:1.7653757706284523e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:173., le:1.7419300973415375e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:2082., le:6.2555852346122265e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:31, quality:1.2542570800781250e+03,
                      le:6.1278892681002617e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.6587941894531250e+03,
                      le:7.5675809383392334e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:6.6649243164062500e+02,
                      le:1.0128120629815385e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:76, quality:4.4644293212890625e+02,
                      le:1.0128120629815385e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.8700408935546875e+02,
                      le:9.6084290742874146e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:2.3875498962402344e+02,
                      le:3.5091884434223175e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:3.1518167114257812e+02,
                      le:6.3163834810256958e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:49, quality:1.5036601257324219e+02,
                      le:1.1024466156959534e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.4195237731933594e+02,
                      le:2.4332754313945770e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:2.3319999694824219e+01,
                      le:8.8647902011871338e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:25., le:6.6224277019500732e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.2401599884033203e+02,
                      le:4.0342733263969421e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:125., le:8.9065587520599365e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:185., le:8.0856066942214966e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:8., le:8.9490157365798950e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.3976770019531250e+02,
                      le:5.6757569313049316e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.1040570068359375e+02,
                      le:3.2946085929870605e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:8.6844154357910156e+01,
                      le:1.1027190089225769e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:77., le:3.8600465655326843e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:4.7426614379882812e+02,
                      le:4.8150911927223206e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.3083999633789062e+02,
                      le:1.0512499809265137e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.8083332061767578e+01,
                      le:1.0722581148147583e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:24., le:4.9938952922821045e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.5452137451171875e+03,
                      le:4.9541302025318146e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.6867849731445312e+02,
                      le:4.9310572445392609e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:1.6704545593261719e+02,
                      le:5.1866018772125244e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:44., le:1.1469256877899170e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:3., le:6.6282230615615845e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.5590169677734375e+03,
                      le:5.3633451461791992e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:41, quality:1.4633698730468750e+03,
                      le:7.4305244197603315e-05 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.4840659179687500e+03,
                      le:2.5488529354333878e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.4810013427734375e+03,
                      le:7.8251981735229492e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:1478., le:9.5802378654479980e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:1.2315384674072266e+02,
                      le:6.3552916049957275e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:13., le:6.6939890384674072e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.4132813720703125e+03,
                      le:1.1756924912333488e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.9352191162109375e+03,
                      le:7.2108104825019836e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.0166558837890625e+02,
                      le:4.3527297675609589e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.9379998779296875e+02,
                      le:6.2259787321090698e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:3.6666667461395264e+00,
                      le:8.3813273906707764e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:3., le:3.6636495590209961e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:5.3409356689453125e+02,
                      le:3.8999952375888824e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.2090490722656250e+02,
                      le:4.1452448815107346e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.0688888549804688e+02,
                      le:1.0512499809265137e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:36., le:2.3837208747863770e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.2759602355957031e+02,
                      le:6.0997021198272705e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.3588275146484375e+02,
                      le:6.5659940242767334e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.3912857055664062e+02,
                      le:2.1728518605232239e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3801449584960938e+02,
                      le:5.5430136620998383e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:138., le:9.1502511501312256e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1.6558709716796875e+03,
                      le:4.9326583743095398e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:93., le:9.7357444465160370e-03 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:4.9897940063476562e+02,
                      le:6.7877441644668579e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.8801666259765625e+02,
                      le:4.1941720247268677e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:128, quality:8.8685188293457031e+01,
                      le:1.9414933631196618e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.0438095092773438e+02,
                      le:4.0152624249458313e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:38, quality:4.0302856445312500e+02,
                      le:2.7852330822497606e-04 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:44, quality:70., le:1.0584509000182152e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.6357989501953125e+03,
                      le:7.5702518224716187e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4.6464678955078125e+02,
                      le:1.1642266064882278e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:1.9761660766601562e+02,
                      le:7.4297142028808594e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:1.1838216400146484e+02,
                      le:8.6551785469055176e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.5151428222656250e+02,
                      le:5.7454347610473633e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:31, quality:2.9857143402099609e+01,
                      le:3.8624950684607029e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.8600000381469727e+01,
                      le:2.9251433908939362e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:5., le:1.8563997745513916e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:3, quality:1.0912954711914062e+02,
                      le:9.1073060035705566e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:113, quality:1.5539584350585938e+02,
                      le:3.5211266949772835e-03 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:181, quality:1.2372058868408203e+02,
                      le:3.3882352709770203e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:52, quality:136., le:1.0332174599170685e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.4058822631835938e+01,
                      le:6.6447812318801880e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:17., le:3.6867618560791016e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:8., le:4.9519228935241699e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4., le:7.7181255817413330e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.0966290283203125e+02,
                      le:6.0618035495281219e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.0221627807617188e+02,
                      le:6.8776708841323853e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:338., le:4.7322064638137817e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:2.6333184814453125e+02,
                      le:1.3389879465103149e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.5525274658203125e+02,
                      le:6.7623400688171387e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:182., le:9.3958979845046997e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.5864822998046875e+03,
                      le:6.6706836223602295e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:185, quality:2.7843972778320312e+02,
                      le:2.3600808344781399e-03 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:19, quality:1.2880952453613281e+02,
                      le:1.1091012507677078e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.7727272033691406e+01,
                      le:6.8694036453962326e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:9.6666669845581055e+00,
                      le:8.2659386098384857e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:3., le:6.5508240461349487e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.5952178955078125e+03,
                      le:2.2499999403953552e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6191368408203125e+03,
                      le:7.2373911738395691e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:5.5333332061767578e+01,
                      le:7.9274380207061768e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:24., le:7.6159191131591797e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1566., le:5.9031875571236014e-04 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8387124023437500e+03,
                      le:5.0461493432521820e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.4347576904296875e+02,
                      le:3.9649713784456253e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.6196224975585938e+02,
                      le:4.2643368244171143e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:8.8233329772949219e+01,
                      le:9.0839159488677979e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.8210525512695312e+01,
                      le:5.8634817600250244e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.4615383148193359e+01,
                      le:5.3375673294067383e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:13., le:3.5918381065130234e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:7.3777778625488281e+01,
                      le:7.3964953422546387e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:4.0357055664062500e+02,
                      le:7.8247260535135865e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.0531915283203125e+02,
                      le:-5.4938185214996338e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.3323880004882812e+02,
                      le:6.4711593091487885e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:129, quality:1.2624427795410156e+02,
                      le:1.0040160268545151e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.2394117736816406e+02,
                      le:8.9642214775085449e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:34., le:6.0802239179611206e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.1602612304687500e+02,
                      le:7.6753854751586914e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:152, quality:4.9210107421875000e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.6790908813476562e+02,
                      le:8.0262613296508789e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.0399999618530273e+01,
                      le:4.1176137328147888e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:5., le:6.2824368476867676e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.3108570861816406e+02,
                      le:9.0524613857269287e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.6321008300781250e+02,
                      le:5.1070040464401245e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:7.8813957214355469e+01,
                      le:2.1652989089488983e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.3309318542480469e+01,
                      le:5.4331649094820023e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:33., le:8.8941478729248047e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:53., le:4.3305795639753342e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:2.1031650390625000e+03,
                      le:6.9987726211547852e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:50, quality:4.2426278686523438e+02,
                      le:2.5320301574538462e-05 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:274., le:2.2376492619514465e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.8562150878906250e+03,
                      le:9.0382367372512817e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:6.3827862548828125e+02,
                      le:2.0229264628142118e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:6.2942706298828125e+02,
                      le:8.1944443285465240e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.7602661132812500e+02,
                      le:9.6589857339859009e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.9193975830078125e+02,
                      le:7.8676140308380127e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:4.0207897949218750e+02,
                      le:4.8151609301567078e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:2.1299636840820312e+02,
                      le:5.0505050458014011e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.6610525512695312e+02,
                      le:1.2514263391494751e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:3.6058822631835938e+01,
                      le:1.2539184652268887e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:3.2222221374511719e+01,
                      le:7.0757901668548584e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9., le:6.8709033727645874e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6., le:9.1357755661010742e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.5009832763671875e+02,
                      le:5.7145241647958755e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.3100862121582031e+02,
                      le:8.5599553585052490e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:2.3001361083984375e+02,
                      le:1.5811966359615326e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:147., le:4.7229290008544922e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.2233333587646484e+02,
                      le:3.0338737368583679e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6., le:8.9005577564239502e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:413., le:4.0849673678167164e-04 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1906., le:1.0455195605754852e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8560023193359375e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.7712738037109375e+02,
                      le:4.8900902271270752e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.6604943847656250e+02,
                      le:3.6592528223991394e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:16., le:8.0037879943847656e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:360., le:4.8510737717151642e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.3863085937500000e+02,
                      le:8.5379606485366821e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:4.9710427856445312e+02,
                      le:9.1575091937556863e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.2918981933593750e+02,
                      le:2.4517988786101341e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.8796380615234375e+02,
                      le:6.1055615544319153e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.0132302856445312e+02,
                      le:4.0941096842288971e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:3.6500546264648438e+02,
                      le:5.4006571881473064e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:133, quality:3.6405264282226562e+02,
                      le:8.2360468804836273e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:3.6125000000000000e+01,
                      le:7.9491257201880217e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:16., le:-5.0908696651458740e-01 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:75., le:1.2183098495006561e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.8910127258300781e+02,
                      le:9.3283579917624593e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:7.5615386962890625e+01,
                      le:2.5506395846605301e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:13., le:7.3974296450614929e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:86, quality:168., le:2.6204818487167358e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2099., le:8.5280977189540863e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.5054157714843750e+03,
                      le:5.0403225031914189e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:200, quality:1.3592041015625000e+03,
                      le:6.4620358170941472e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.7154707031250000e+03,
                      le:3.9265775680541992e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.9584571533203125e+03,
                      le:6.1875421553850174e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:3.4992715454101562e+02,
                      le:9.8291718959808350e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:1.1415070343017578e+02,
                      le:5.6591558456420898e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:7.0371429443359375e+01,
                      le:1.0427272319793701e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:56., le:4.4956225901842117e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3.1250000000000000e+01,
                      le:9.0143668651580811e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:98., le:2.2123893722891808e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:4.4725531005859375e+02,
                      le:2.9166666790843010e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:180, quality:4.0697808837890625e+02,
                      le:9.3283579917624593e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.2868429565429688e+02,
                      le:4.8022961616516113e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.8442201232910156e+02,
                      le:8.8688528537750244e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.0349232482910156e+02,
                      le:6.6900092363357544e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:17., le:9.0135282278060913e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:92., le:7.3078773915767670e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.7692376708984375e+02,
                      le:4.9267210066318512e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8875000000000000e+02,
                      le:3.3787645399570465e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:2.0250000000000000e+01,
                      le:5.7415437698364258e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:8., le:5.5399060249328613e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.2092356109619141e+02,
                      le:1.7679642885923386e-02 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:28., le:6.2555852346122265e-03 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.4373444824218750e+03,
                      le:8.7673418223857880e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8122521972656250e+03,
                      le:5.0223007798194885e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.8353308105468750e+02,
                      le:5.6109809875488281e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.0830096435546875e+02,
                      le:4.1464231908321381e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:30, quality:4.2896026611328125e+02,
                      le:3.8772758096456528e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.1868017578125000e+02,
                      le:6.4732515811920166e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:6.1428570747375488e+00,
                      le:6.5059006214141846e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:5., le:5.4156446456909180e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4., le:5.7643097639083862e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:4.1523001098632812e+02,
                      le:4.8161530494689941e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:2.1750921630859375e+02,
                      le:6.2266498571261764e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4., le:9.8508203029632568e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:2.0406329345703125e+02,
                      le:4.6969693899154663e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:79., le:9.5686781406402588e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:88, quality:1.5486163330078125e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.3687782287597656e+02,
                      le:3.3120445907115936e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:1.3270204162597656e+02,
                      le:4.2397558689117432e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:48, quality:1.3012500000000000e+02,
                      le:5.7803466916084290e-04 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:144., le:1.0312500000000000e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:7., le:2.3861065506935120e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:216, quality:1.4925000000000000e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:8., le:4.3297696113586426e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:7.2978326416015625e+02,
                      le:4.0875291824340820e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.5620120239257812e+02,
                      le:8.3916425704956055e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.2636526489257812e+02,
                      le:4.8965223133563995e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:313., le:3.7868801504373550e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.4000000953674316e+00,
                      le:9.5979988574981689e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:5., le:9.9069416522979736e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.9102777099609375e+02,
                      le:8.2452440261840820e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:72., le:6.8559402227401733e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:70, quality:148., le:4.3518096208572388e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.5120776367187500e+03,
                      le:8.6345374584197998e-02 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:592., le:4.3762020766735077e-02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.6690860595703125e+03,
                      le:6.6220092773437500e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1.4840159912109375e+03,
                      le:3.4407711029052734e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5108424072265625e+03,
                      le:9.8044395446777344e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.5311534423828125e+03,
                      le:2.5100402534008026e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:164, quality:1.4041905517578125e+03,
                      le:2.6205449830740690e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.0934125976562500e+03,
                      le:7.1437197923660278e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:8.5052635192871094e+01,
                      le:7.6812934875488281e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:38., le:5.1204860210418701e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.0602857666015625e+03,
                      le:4.3262768536806107e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7., le:1.1055948734283447e+00 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.7100610351562500e+02,
                      le:2.8231841325759888e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:2.3961817932128906e+02,
                      le:7.9543650150299072e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:8.9740257263183594e+01,
                      le:7.9491257201880217e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:7.5153846740722656e+01,
                      le:2.5470867753028870e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:13., le:9.7553610801696777e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.5992842102050781e+02,
                      le:8.8890326023101807e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:15., le:8.8141894340515137e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.7752175903320312e+02,
                      le:3.1889194250106812e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:33., le:1.5872737765312195e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.0704545593261719e+02,
                      le:8.6773598194122314e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.7242105102539062e+02,
                      le:1.5188750624656677e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:19., le:6.9265198707580566e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.1000975036621094e+02,
                      le:7.3637652397155762e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.0308332824707031e+02,
                      le:1.2441666424274445e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:24., le:8.9478701353073120e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.5514011230468750e+03,
                      le:1.0360688902437687e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7427886962890625e+03,
                      le:7.3798614740371704e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:6.1617260742187500e+02,
                      le:6.6587992012500763e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:5.0803521728515625e+02,
                      le:3.2566744834184647e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.6398785400390625e+02,
                      le:7.1911239624023438e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.7653778076171875e+02,
                      le:6.4238756895065308e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:177, quality:3.1545454025268555e+01,
                      le:6.3051702454686165e-04 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:2.9571428298950195e+01,
                      le:8.5317456722259521e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:7., le:1.0560146532952785e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5.0645832061767578e+01,
                      le:4.4828420877456665e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:7.0985504150390625e+01,
                      le:7.2153848409652710e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:5.1394443511962891e+01,
                      le:3.8509905338287354e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:3.9583332061767578e+01,
                      le:7.9491259530186653e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.2090909957885742e+01,
                      le:8.2025158405303955e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:21., le:7.2111511230468750e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:24., le:7.3874019086360931e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.7355252075195312e+02,
                      le:4.1614212095737457e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.6148468017578125e+02,
                      le:5.8019258081912994e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:6., le:5.1018851995468140e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.6060655212402344e+02,
                      le:3.5385385155677795e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:1.6036264038085938e+02,
                      le:9.1162389144301414e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.6000865173339844e+02,
                      le:1.3295710086822510e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:77., le:5.9351164102554321e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:105., le:7.0088344812393188e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.2654075622558594e+02,
                      le:1.7441724240779877e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:21., le:1.2580734491348267e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.4512645263671875e+03,
                      le:9.9879103899002075e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:25, quality:4.1386154174804688e+02,
                      le:6.0459494125097990e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:80, quality:2.7656353759765625e+02,
                      le:2.3717875592410564e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:80, quality:2.6189398193359375e+02,
                      le:1.5092061948962510e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:52, quality:2.5569041442871094e+02,
                      le:2.2291574627161026e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:84, quality:1.1749755859375000e+02,
                      le:1.7856080085039139e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:205., le:7.2602704167366028e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:142., le:7.3462373018264771e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:20., le:7.3447138071060181e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:191., le:3.5217799246311188e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.2162915039062500e+03,
                      le:2.6293706893920898e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:1.3059572753906250e+03,
                      le:2.3323050141334534e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:1.2951309814453125e+03,
                      le:6.2411212921142578e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.2809605712890625e+03,
                      le:9.0031254291534424e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.3147825927734375e+03,
                      le:9.2741936445236206e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:23., le:3.2716560363769531e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:418., le:5.1850664615631104e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7411904296875000e+03,
                      le:7.2720742225646973e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.5597009277343750e+02,
                      le:6.2581139802932739e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:168, quality:5.2715814208984375e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:3.9263159179687500e+02,
                      le:7.5797915458679199e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.8885715484619141e+01,
                      le:-5.3741121292114258e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:4.8031640625000000e+02,
                      le:3.4480374306440353e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.4813317871093750e+02,
                      le:3.0632346868515015e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.9397552490234375e+02,
                      le:7.7911895513534546e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:19., le:9.3703699111938477e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:284., le:1.3004228472709656e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.2954867553710938e+02,
                      le:7.2079080343246460e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:2.1583738708496094e+02,
                      le:3.2564103603363037e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.3283419799804688e+02,
                      le:4.2429335415363312e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:2.0523474121093750e+02,
                      le:5.1355421543121338e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:2.0345787048339844e+02,
                      le:5.0774931907653809e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.8539131164550781e+02,
                      le:6.9895833730697632e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:46., le:6.5245097875595093e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:3.5057144165039062e+01,
                      le:1.7400932312011719e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:7.0166664123535156e+01,
                      le:1.3008631765842438e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:12., le:9.2988717555999756e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.5005443115234375e+03,
                      le:1.9312475342303514e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:8.0072937011718750e+02,
                      le:8.1916499137878418e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:551., le:5.1435407251119614e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.9185314941406250e+02,
                      le:8.0893146991729736e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:8.1078987121582031e+01,
                      le:7.2100567817687988e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.6809524536132812e+01,
                      le:3.3098769187927246e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.6555555343627930e+01,
                      le:7.1129274368286133e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:9., le:6.4318180084228516e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:40., le:9.6741938591003418e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:349., le:6.1686784029006958e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.0227879638671875e+03,
                      le:2.2664554417133331e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3., le:9.0084612369537354e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1035., le:6.3432991504669189e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:9., le:8.9697206020355225e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6996411132812500e+03,
                      le:7.5654262304306030e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.7429760742187500e+02,
                      le:7.8375530242919922e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.0279592895507812e+02,
                      le:3.9930202066898346e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:2.2400897216796875e+02,
                      le:5.7805949449539185e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:223., le:4.5950274914503098e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.7232501220703125e+02,
                      le:5.6616075336933136e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:2.2071427917480469e+02,
                      le:1.3674953579902649e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:42., le:8.1808701157569885e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.8464419555664062e+02,
                      le:3.6150234937667847e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.5143698120117188e+02,
                      le:3.3314132690429688e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:41., le:6.0262091457843781e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.9134530639648438e+02,
                      le:6.5488493442535400e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.5720767211914062e+02,
                      le:6.7894232273101807e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:3.3069232177734375e+02,
                      le:9.3109870795160532e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.8578421020507812e+02,
                      le:5.4562304168939590e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.1464895629882812e+02,
                      le:2.5550346821546555e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:15., le:4.2542222142219543e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:128., le:1.0501152276992798e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:91., le:7.8996229171752930e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:5.5896553039550781e+01,
                      le:2.8861257433891296e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.7076923370361328e+01,
                      le:6.5277203917503357e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:24, quality:26., le:4.9757280945777893e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:56, quality:1.5216646728515625e+03,
                      le:2.6970577891916037e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.6135272216796875e+03,
                      le:8.5683113336563110e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.6845916748046875e+03,
                      le:5.1398026698734611e-05 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.6179470214843750e+03,
                      le:5.7603688910603523e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.6582758789062500e+03,
                      le:5.8577422052621841e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:29., le:5.0411522388458252e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:185, quality:1.4305235290527344e+02,
                      le:2.2487883269786835e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:46, quality:1.5167088317871094e+02,
                      le:1.1518083192640916e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.4668125915527344e+02,
                      le:4.6458229422569275e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:1.3525000000000000e+02,
                      le:3.4027892351150513e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:8., le:9.0836942195892334e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:1.8333333969116211e+01,
                      le:4.9897855520248413e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:6., le:1.2481482028961182e+00 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.5575330810546875e+03,
                      le:5.0403225031914189e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:184, quality:1.4174653320312500e+03,
                      le:9.6930534346029162e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:2.0441745605468750e+03,
                      le:8.3125615119934082e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:112, quality:1.6685695800781250e+03,
                      le:1.2135922443121672e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6645804443359375e+03,
                      le:6.9177448749542236e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:8, quality:16., le:6.9993561506271362e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:5.6666665077209473e+00,
                      le:8.7412816286087036e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:3., le:2.5270324200391769e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1.6554539794921875e+03,
                      le:1.2449265923351049e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:1.3942707519531250e+03,
                      le:5.4856604337692261e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:5.2977325439453125e+02,
                      le:-1.8337544798851013e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:499., le:8.8915723562240601e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:4.2496238708496094e+01,
                      le:1.6633757948875427e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:38., le:8.8471281528472900e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:14., le:6.6150523722171783e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:9.2328570556640625e+02,
                      le:1.1509741097688675e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:7., le:1.5333673357963562e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:5.7387329101562500e+02,
                      le:1.3639622926712036e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.0383755493164062e+02,
                      le:7.8676140308380127e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.1472727203369141e+02,
                      le:6.5519022941589355e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2530136871337891e+02,
                      le:5.8548349887132645e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.2116975402832031e+02,
                      le:6.6617792844772339e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.3617647171020508e+01,
                      le:8.7893319129943848e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:25, quality:16., le:6.6844923421740532e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:17., le:2.7412468194961548e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:1.0353763580322266e+02,
                      le:9.3808630481362343e-04 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:93., le:2.6210924983024597e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:80, quality:2.9430670166015625e+02,
                      le:9.4517960678786039e-04 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.9742382812500000e+02,
                      le:5.5582153797149658e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.9410739135742188e+02,
                      le:7.0249652862548828e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:298., le:7.0624969899654388e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.5868920898437500e+02,
                      le:6.0965649783611298e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:4.8222122192382812e+02,
                      le:3.1944446265697479e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:443., le:1.2620192766189575e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:9.4581398010253906e+01,
                      le:4.2497292160987854e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:86., le:6.8335130810737610e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8330699462890625e+03,
                      le:7.2124823927879333e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:152, quality:6.0946099853515625e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.9251580810546875e+02,
                      le:5.5947160720825195e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.5685687255859375e+02,
                      le:1.0539772510528564e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.7013330078125000e+02,
                      le:7.6159191131591797e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.3658862304687500e+02,
                      le:4.1232749819755554e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.9139291381835938e+02,
                      le:5.0331747531890869e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.8982461547851562e+02,
                      le:1.0817819833755493e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.0902630615234375e+02,
                      le:9.3096143007278442e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:198., le:3.3840665221214294e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:6.3939559936523438e+01,
                      le:6.9930072641000152e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:28., le:4.8185270279645920e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:52., le:5.0000000000000000e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:1.0601869201660156e+02,
                      le:6.0208696126937866e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:107., le:2.0454545319080353e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.5967295837402344e+02,
                      le:6.7409718036651611e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:1.4548365783691406e+02,
                      le:4.7588124871253967e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4957142639160156e+02,
                      le:7.1582031250000000e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7., le:9.4777297973632812e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.4983871459960938e+02,
                      le:7.5775647163391113e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.8153308868408203e+01,
                      le:8.8995122909545898e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:41., le:4.8991259932518005e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:217, quality:1.8200000762939453e+01,
                      le:3.2310178503394127e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:4., le:3.6438441276550293e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.7837559814453125e+03,
                      le:7.5654262304306030e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:303., le:1.1178388958796859e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1811., le:6.8654382228851318e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8264234619140625e+03,
                      le:8.5599076747894287e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.6855246582031250e+03,
                      le:1.9080658676102757e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7555999755859375e+03,
                      le:6.6432550549507141e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:117., le:3.5932905972003937e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8., le:4.0552970021963120e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:66, quality:6.3556292724609375e+02,
                      le:2.5320301574538462e-05 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.2030194091796875e+02,
                      le:7.9711484909057617e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:168, quality:6.3006860351562500e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.0214685058593750e+02,
                      le:8.7163710594177246e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:34, quality:1.8216017150878906e+02,
                      le:8.9469011873006821e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.4105714416503906e+02,
                      le:4.9529781937599182e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9., le:7.3903456330299377e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:140., le:5.3834851831197739e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.0203076934814453e+02,
                      le:3.4372308850288391e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:65., le:8.2212603092193604e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.3562121582031250e+02,
                      le:7.7113819122314453e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:5.2340881347656250e+02,
                      le:1.6721054911613464e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.2431732177734375e+02,
                      le:8.8097131252288818e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.6888889312744141e+01,
                      le:2.5274725630879402e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:7., le:5.7191699743270874e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.0703515625000000e+02,
                      le:7.9660892486572266e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.0619354248046875e+02,
                      le:5.4814942181110382e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:93., le:5.4834015667438507e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:48, quality:18., le:1.3377000577747822e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:30, quality:1.2861451416015625e+03,
                      le:3.7592716515064240e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.6090335693359375e+03,
                      le:8.0773085355758667e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:6.1344464111328125e+02,
                      le:5.6856172159314156e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.0383374023437500e+02,
                      le:6.0666393488645554e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.5902600097656250e+02,
                      le:6.3075935840606689e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:5.3501489257812500e+02,
                      le:3.1937789916992188e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:164, quality:5.3401757812500000e+02,
                      le:9.0744101908057928e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:455., le:4.7104828059673309e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:2.3880296325683594e+02,
                      le:7.3079252243041992e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:203., le:6.3206233084201813e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.5983118896484375e+03,
                      le:6.8389552831649780e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:116, quality:1.4831892089843750e+03,
                      le:2.9347825795412064e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6131439208984375e+03,
                      le:8.4065592288970947e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:86, quality:1.5320207519531250e+03,
                      le:4.5054268836975098e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1539., le:7.7503383159637451e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:8.8782806396484375e+01,
                      le:2.8661213815212250e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.8421051025390625e+01,
                      le:-3.1986206769943237e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:19., le:-6.8381488323211670e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:180, quality:6.6030303955078125e+01,
                      le:6.0836501419544220e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:66., le:5.0000000000000000e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8329334716796875e+03,
                      le:7.2215318679809570e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.7453430175781250e+02,
                      le:4.5081689953804016e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:3.6026586914062500e+02,
                      le:1.8398622050881386e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:3.6398620605468750e+02,
                      le:4.8928743600845337e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.0991110229492188e+02,
                      le:1.0597642660140991e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:164, quality:3.0905789184570312e+02,
                      le:1.5479875728487968e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3.0518948364257812e+02,
                      le:4.6813666820526123e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:9.3021507263183594e+01,
                      le:2.3845165967941284e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:93., le:8.1762242317199707e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:84, quality:10., le:1.9230769947171211e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.2666666984558105e+01,
                      le:8.2186371088027954e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:3., le:2.0485144853591919e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.2165933990478516e+02,
                      le:6.8921095132827759e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:91., le:6.2575697898864746e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:26., le:9.7267669439315796e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.7793811035156250e+02,
                      le:8.6345374584197998e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:4.0497976684570312e+02,
                      le:9.9854052066802979e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.4654792785644531e+02,
                      le:1.0407978296279907e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:15., le:1.2183098495006561e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:1.3506451416015625e+02,
                      le:9.9261063337326050e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:31., le:2.3847375996410847e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:2.9535147094726562e+02,
                      le:9.0734589099884033e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.9510684204101562e+02,
                      le:7.9245448112487793e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.2292810058593750e+02,
                      le:7.2217011451721191e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:2.7907806396484375e+02,
                      le:3.1339195370674133e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:1.8806233215332031e+02,
                      le:2.5372689589858055e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.9123684692382812e+02,
                      le:6.8813252449035645e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.2447387695312500e+01,
                      le:5.4391060024499893e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:3.7888889312744141e+01,
                      le:6.9499947130680084e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:35., le:6.1214350163936615e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:121., le:3.6261555552482605e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:9.4058822631835938e+01,
                      le:8.8853895664215088e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2400001525878906e+01,
                      le:9.8183763027191162e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5., le:8.5162836313247681e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.5913186035156250e+03,
                      le:7.8636348247528076e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:243., le:3.3005461096763611e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6855350341796875e+03,
                      le:1.0378769040107727e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5309645996093750e+03,
                      le:9.7350466251373291e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1354., le:3.3265195786952972e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8378485107421875e+03,
                      le:7.2108104825019836e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.4624041748046875e+02,
                      le:3.9594374597072601e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5.3652227783203125e+02,
                      le:6.3146197795867920e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:137, quality:4.7241870117187500e+02,
                      le:2.0566418766975403e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.8872726440429688e+02,
                      le:6.1428114771842957e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:11., le:7.1062093973159790e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:200, quality:4.2297033691406250e+02,
                      le:6.4620358170941472e-04 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:4.4937863159179688e+02,
                      le:1.5144509077072144e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.2700610351562500e+02,
                      le:5.9462332725524902e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:327., le:8.9392971992492676e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:1.3759812927246094e+02,
                      le:2.0425571128726006e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:1.7408064270019531e+02,
                      le:5.0628542900085449e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:8.7888885498046875e+01,
                      le:2.1790170669555664e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:90., le:4.9398142099380493e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.9647985839843750e+03,
                      le:1.0980501770973206e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.6212574462890625e+03,
                      le:5.1728840917348862e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:101., le:7.7728919684886932e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:4.2639511108398438e+02,
                      le:7.7290469408035278e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:37, quality:3.9280999755859375e+02,
                      le:6.5990424156188965e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:164, quality:200., le:1.4297124743461609e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.5641760253906250e+03,
                      le:7.6320922374725342e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.0532174682617188e+02,
                      le:6.2724016606807709e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.8308175659179688e+02,
                      le:-5.3409719467163086e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.0935742187500000e+02,
                      le:-5.8637410402297974e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:18., le:5.9451885521411896e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:203., le:7.2942264378070831e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.0689111328125000e+02,
                      le:4.3080829083919525e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:291., le:8.0621516704559326e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:1.2428571319580078e+02,
                      le:7.0281126536428928e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:28., le:1.0549177415668964e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:4.7133911132812500e+02,
                      le:8.7743110954761505e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.3279449462890625e+02,
                      le:6.8530246615409851e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.4794692993164062e+02,
                      le:5.4613269865512848e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:1.8905390930175781e+02,
                      le:5.6614297628402710e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.3376470947265625e+02,
                      le:9.0049552917480469e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:1.0645135498046875e+02,
                      le:5.8275059564039111e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1643077087402344e+02,
                      le:4.8165373504161835e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.3051280975341797e+01,
                      le:9.7798788547515869e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:39., le:6.9318187236785889e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:5., le:2.0041441917419434e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:3.6680000305175781e+01,
                      le:2.7393490076065063e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:25., le:1.6707581281661987e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:81., le:6.7794609069824219e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.0827825927734375e+02,
                      le:1.2492424249649048e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.0744638061523438e+02,
                      le:1.6017776727676392e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.0105262756347656e+01,
                      le:6.6376340389251709e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:19., le:9.8206591606140137e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:43., le:1.7241092398762703e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.5603372802734375e+03,
                      le:6.6706836223602295e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:32, quality:3.1450317382812500e+02,
                      le:3.1315633654594421e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:1.4794737243652344e+02,
                      le:3.3560913801193237e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.6333333969116211e+01,
                      le:8.2186371088027954e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:6., le:2.6383429765701294e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.6034519042968750e+03,
                      le:8.3012819290161133e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5190052490234375e+03,
                      le:6.6471016407012939e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1509., le:6.2337663024663925e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:118., le:7.3407076299190521e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1.5785428466796875e+03,
                      le:6.1196736060082912e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:2.0747868652343750e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:6.2813800048828125e+02,
                      le:4.4753141701221466e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.1960382080078125e+02,
                      le:9.6510368585586548e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:6.3129809570312500e+02,
                      le:4.4963993132114410e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:164, quality:3.5667526245117188e+02,
                      le:1.5479875728487968e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:3.6079058837890625e+02,
                      le:1.6398714482784271e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:3.7385156250000000e+02,
                      le:6.8376068957149982e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:368., le:9.7113907337188721e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:13., le:6.1744546890258789e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:3.4804550170898438e+02,
                      le:3.0857343226671219e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.4044378662109375e+02,
                      le:9.4752943515777588e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:25., le:8.1993329524993896e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.2960000610351562e+02,
                      le:1.1762244999408722e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.8804254150390625e+02,
                      le:8.8635033369064331e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.3712245178222656e+02,
                      le:1.6066691279411316e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8661030273437500e+03,
                      le:8.5599076747894287e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:112, quality:1.5038728027343750e+03,
                      le:6.8775791442021728e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.7280277099609375e+03,
                      le:9.0621426701545715e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.7179599609375000e+03,
                      le:4.8572678118944168e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:75., le:3.2154340296983719e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.6921942138671875e+02,
                      le:9.6148806810379028e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:66, quality:3.6378237915039062e+02,
                      le:2.5320301574538462e-05 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.6022625732421875e+02,
                      le:7.1600294113159180e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:9.0860000610351562e+01,
                      le:5.0000000000000000e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:9.8285713195800781e+01,
                      le:2.9498524963855743e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:6., le:6.5059006214141846e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.4844488525390625e+02,
                      le:1.5585517510771751e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:2.1700921630859375e+02,
                      le:5.0000000000000000e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.1516667175292969e+02,
                      le:5.9099817276000977e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:12., le:3.7453183904290199e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:5.9421051025390625e+01,
                      le:-1.0224491357803345e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:1.7111110687255859e+01,
                      le:8.8113229721784592e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.6333333969116211e+01,
                      le:1.3055555820465088e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6., le:8.1833410263061523e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.0568225097656250e+02,
                      le:8.6743646860122681e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:217, quality:278., le:1.6857721493579447e-04 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:1.4244444274902344e+02,
                      le:9.8928248882293701e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:11, quality:18., le:8.8936102390289307e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.7870562744140625e+02,
                      le:7.2129034996032715e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.2371405029296875e+02,
                      le:3.6541470885276794e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:549., le:6.0618035495281219e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.4153846740722656e+01,
                      le:4.8751421272754669e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:19, quality:8.8000001907348633e+00,
                      le:8.0283530056476593e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:10., le:1.9388508796691895e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6989938964843750e+03,
                      le:8.3736240863800049e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:153, quality:1.5253055419921875e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.7016533203125000e+03,
                      le:8.5690653324127197e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.8450106201171875e+03,
                      le:6.8677395582199097e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:1.6880372314453125e+03,
                      le:1.0835913009941578e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:479., le:7.8012818098068237e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:1.6500000000000000e+01,
                      le:-5.8329355716705322e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4., le:2.6956729590892792e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:63, quality:2.0685798645019531e+02,
                      le:1.1987533071078360e-04 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:221, quality:7.0219856262207031e+01,
                      le:1.8687119882088155e-04 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:8.7608695983886719e+01,
                      le:6.6948711872100830e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:7.7686271667480469e+01,
                      le:3.2678002119064331e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:4.5750000000000000e+01,
                      le:2.5637730956077576e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.5999999046325684e+00,
                      le:9.8848688602447510e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:5., le:-6.2330138683319092e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:50, quality:4.5523239135742188e+02,
                      le:5.5353104835376143e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:5.0412579345703125e+02,
                      le:1.3380281627178192e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4.5221282958984375e+02,
                      le:2.4327951669692993e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:5.1633123779296875e+02,
                      le:1.9010406732559204e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:4.1020779418945312e+02,
                      le:9.1575091937556863e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.3498941040039062e+02,
                      le:5.8821067214012146e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.6818695068359375e+02,
                      le:6.0666393488645554e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:263., le:7.4650692939758301e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:39, quality:1.0917646789550781e+02,
                      le:5.6947610573843122e-04 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:9.6180000305175781e+01,
                      le:9.9941718578338623e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:100., le:7.5253498554229736e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:36., le:3.4734074026346207e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:219., le:7.0572507381439209e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.1142604064941406e+02,
                      le:3.9531975984573364e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:169., le:9.6271896362304688e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:82., le:1.5573358535766602e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8309376220703125e+03,
                      le:5.0223007798194885e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.6270135498046875e+02,
                      le:4.4961981475353241e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.5384033203125000e+02,
                      le:7.9711484909057617e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.0414286041259766e+02,
                      le:4.3695574998855591e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.0163522338867188e+02,
                      le:1.8586885184049606e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6., le:8.9380407333374023e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:106., le:4.9849396944046021e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:5.6541229248046875e+02,
                      le:2.0229264628142118e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:4.1985189819335938e+02,
                      le:9.8440140485763550e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.2419088745117188e+02,
                      le:3.2210013270378113e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.4500000000000000e+01,
                      le:7.7542471885681152e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:4., le:8.8787013292312622e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.3341998291015625e+02,
                      le:6.0965649783611298e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:166, quality:9.6087913513183594e+01,
                      le:9.7465887665748596e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.9022224426269531e+01,
                      le:5.7455730438232422e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:8.8500000000000000e+01,
                      le:5.4801744222640991e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:4., le:8.9863896369934082e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:85., le:6.5028727054595947e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:2.0104952392578125e+03,
                      le:1.0128120629815385e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.6460559082031250e+03,
                      le:4.7794908285140991e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.6063571777343750e+03,
                      le:8.8862948119640350e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:140., le:4.9649041891098022e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:80., le:6.5007223747670650e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.5160021972656250e+03,
                      le:8.0773085355758667e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5.8094390869140625e+02,
                      le:6.3163834810256958e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:66, quality:6.1210980224609375e+02,
                      le:2.5320301574538462e-05 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:4.6981988525390625e+02,
                      le:1.7751971259713173e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2853796386718750e+02,
                      le:7.8295207023620605e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:25., le:7.2390437126159668e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:3.2499136352539062e+02,
                      le:1.5092061948962510e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:3.3043109130859375e+02,
                      le:1.3750000298023224e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.3405355834960938e+02,
                      le:7.7523684501647949e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.3078262329101562e+02,
                      le:8.0777543783187866e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.9571428298950195e+01,
                      le:6.2604165077209473e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:7., le:-5.3436928987503052e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:7., le:8.7983083724975586e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.7270758056640625e+02,
                      le:9.7607147693634033e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.2079562377929688e+02,
                      le:9.3746691942214966e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:4.2125000000000000e+01,
                      le:4.1773483157157898e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:16., le:2.2376492619514465e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.0708695983886719e+02,
                      le:1.3553415238857269e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.0500975036621094e+02,
                      le:5.7254850864410400e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:205., le:6.2704491615295410e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.7732258605957031e+02,
                      le:7.3283040523529053e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.5066667175292969e+02,
                      le:8.8399815559387207e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:65, quality:21., le:8.1024961546063423e-03 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:57., le:4.9668435007333755e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:39, quality:2.0909861755371094e+02,
                      le:2.9459547996520996e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:39, quality:1.9704232788085938e+02,
                      le:1.4722222089767456e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:189., le:1.9835706055164337e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:17., le:1.5577276051044464e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.5829775390625000e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:105, quality:2.9861029052734375e+02,
                      le:1.6857721493579447e-04 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:189, quality:2.5290498352050781e+02,
                      le:1.6857721493579447e-04 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.0626315307617188e+02,
                      le:7.4242061376571655e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:38., le:4.9158656597137451e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1742., le:8.4779098629951477e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.6921405029296875e+03,
                      le:7.3066973686218262e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.4193017578125000e+02,
                      le:8.0185562372207642e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:5.9510949707031250e+02,
                      le:2.0229264628142118e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.9832189941406250e+02,
                      le:9.7925877571105957e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.7695001220703125e+02,
                      le:9.3958967924118042e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:11., le:1.5164318680763245e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:161, quality:1.0666666984558105e+01,
                      le:4.1118421358987689e-04 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:12., le:6.5789766609668732e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.7816433715820312e+02,
                      le:8.1439262628555298e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:3.7725192260742188e+02,
                      le:5.4006571881473064e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.7554168701171875e+02,
                      le:3.1535762548446655e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:40., le:4.9854446202516556e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.4557144165039062e+02,
                      le:5.9606897830963135e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:6.2857141494750977e+00,
                      le:4.5714285969734192e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:7., le:2.7199111878871918e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:1.4688990783691406e+02,
                      le:1.9600156520027667e-04 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.5328263854980469e+02,
                      le:8.7687164545059204e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:132, quality:1.4621348571777344e+02,
                      le:1.8656715983524919e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.7601290893554688e+02,
                      le:5.6014858186244965e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:155., le:2.6580628007650375e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:1.2434285736083984e+02,
                      le:1.7370891571044922e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:6.5750000000000000e+01,
                      le:1.7032967507839203e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:6.6666665077209473e+00,
                      le:3.1474694609642029e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:3., le:9.2175722122192383e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1.6970273437500000e+03,
                      le:1.0163621604442596e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:1.4706870117187500e+03,
                      le:1.2598183006048203e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6267031250000000e+03,
                      le:8.6695969104766846e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.5480728759765625e+03,
                      le:7.1660920977592468e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5470563964843750e+03,
                      le:5.7405602931976318e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5464807128906250e+03,
                      le:8.3801925182342529e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:18., le:5.7235367596149445e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.5413333740234375e+03,
                      le:5.9416711330413818e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:6., le:1.8394076824188232e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:1.0877628326416016e+02,
                      le:6.9406926631927490e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:48, quality:1.2899999618530273e+01,
                      le:7.5528700836002827e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:20., le:6.3151068985462189e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:1.0729357910156250e+02,
                      le:2.9284369945526123e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:109., le:6.1167560517787933e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:296., le:3.4823858737945557e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.5162344970703125e+03,
                      le:1.0266284225508571e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.8216114501953125e+03,
                      le:7.4508929252624512e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:5.7914007568359375e+02,
                      le:1.8371939659118652e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.2970880126953125e+02,
                      le:9.8772466182708740e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:5.0484643554687500e+02,
                      le:2.7472528163343668e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.8702642822265625e+02,
                      le:6.3904100656509399e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.1615385055541992e+01,
                      le:1.2539184652268887e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:39., le:5.7769734412431717e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.6942242431640625e+02,
                      le:9.8508203029632568e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:232., le:5.4051315784454346e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:152., le:5.6861214339733124e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:282., le:7.7811169624328613e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:1.6571257324218750e+03,
                      le:1.6857721493579447e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.5702104492187500e+03,
                      le:8.3570611476898193e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:63, quality:56., le:2.8351698070764542e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.7523295898437500e+03,
                      le:4.8541281372308731e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.2842857360839844e+02,
                      le:7.1682333946228027e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:5., le:8.9514291286468506e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4., le:6.1919506639242172e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1641., le:8.9778327941894531e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:4.1066665649414062e+02,
                      le:6.9587844610214233e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3., le:9.9660229682922363e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.2903105468750000e+03,
                      le:7.7216851711273193e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:8.7756506347656250e+02,
                      le:8.8945902884006500e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:152, quality:6.2547845458984375e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:8.5353833007812500e+02,
                      le:6.6206443309783936e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:8.0334320068359375e+02,
                      le:3.9041715860366821e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:5.8140728759765625e+02,
                      le:4.7880232334136963e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:5.5933666992187500e+02,
                      le:3.0694669112563133e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:5.7361291503906250e+02,
                      le:4.4061589986085892e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.1736841201782227e+01,
                      le:-5.6257015466690063e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.1420959472656250e+02,
                      le:4.3697290122509003e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:21, quality:46., le:3.2083332538604736e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:301., le:8.3754646778106689e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:1.2107307128906250e+03,
                      le:8.8298982381820679e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.9428218078613281e+02,
                      le:9.0535396337509155e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.3847525024414062e+02,
                      le:6.8512928485870361e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.9227471923828125e+02,
                      le:5.8259791135787964e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.7276922607421875e+02,
                      le:8.9879077672958374e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.3930718994140625e+02,
                      le:6.0966134071350098e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3608187866210938e+02,
                      le:5.4610624909400940e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:1.0240000152587891e+02,
                      le:4.2480570077896118e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:30., le:8.8910621404647827e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:3.5500000000000000e+01,
                      le:7.5757573358714581e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.7378637695312500e+03,
                      le:7.5654262304306030e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.3766168212890625e+02,
                      le:6.0606345534324646e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.8148223876953125e+02,
                      le:7.0194250345230103e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.5441204833984375e+02,
                      le:1.3355615139007568e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.6414505004882812e+02,
                      le:9.5155978202819824e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.2902040100097656e+02,
                      le:1.8707484006881714e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:98., le:3.1347961630672216e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:2.7789276123046875e+02,
                      le:1.8122676014900208e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:2.1702807617187500e+02,
                      le:2.3787878453731537e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.2673649597167969e+02,
                      le:3.9087176322937012e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:1.5801281738281250e+02,
                      le:2.5091506540775299e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:156., le:9.8269844055175781e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.2305882263183594e+02,
                      le:9.2939311265945435e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.2285713195800781e+01,
                      le:9.0915030241012573e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:7., le:6.3589501380920410e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:9, quality:3.7267910766601562e+02,
                      le:9.5903789997100830e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:268., le:2.1599243581295013e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.5817293701171875e+03,
                      le:2.7502749580889940e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:168, quality:1.6918175048828125e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.6731719970703125e+03,
                      le:1.9590643048286438e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:1.5894486083984375e+03,
                      le:2.5048123672604561e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:1.2541379394531250e+03,
                      le:5.5749166011810303e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:72., le:9.2879254370927811e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1194., le:1.0755674839019775e+00 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.7857124023437500e+03,
                      le:8.5599076747894287e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.7053757324218750e+03,
                      le:8.3485257625579834e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:235., le:6.9377385079860687e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.6363459472656250e+03,
                      le:4.9431818723678589e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.6102073974609375e+03,
                      le:-6.6791939735412598e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.6062869873046875e+03,
                      le:8.1916499137878418e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.5020256347656250e+03,
                      le:7.5749266147613525e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.1571428680419922e+02,
                      le:1.5592902898788452e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:64, quality:1.2157895088195801e+01,
                      le:1.5092061948962510e-04 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:19., le:7.1799314022064209e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:216, quality:5.8852917480468750e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.5958911132812500e+02,
                      le:8.6021274328231812e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:5.5026977539062500e+02,
                      le:1.8371939659118652e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.0075195312500000e+02,
                      le:8.2106721401214600e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.7868518066406250e+02,
                      le:1.0844977200031281e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.8125000000000000e+02,
                      le:7.6957416534423828e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8., le:4.1493955254554749e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.1859378051757812e+02,
                      le:4.1464231908321381e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.2554467773437500e+02,
                      le:7.1640068292617798e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:2.2907826232910156e+02,
                      le:1.6907340288162231e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:39, quality:1.2594999694824219e+02,
                      le:1.6659034788608551e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2895364379882812e+02,
                      le:5.5155877023935318e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4323529052734375e+02,
                      le:9.0088695287704468e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:17., le:4.9027994275093079e-02 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:7.9142860412597656e+01,
                      le:4.5675888657569885e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.5000000000000000e+00,
                      le:4.9539059400558472e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:3., le:2.7226462960243225e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.9564994812011719e+02,
                      le:9.7614538669586182e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:114, quality:134., le:1.4124293811619282e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:128., le:1.1576695367693901e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7953133544921875e+03,
                      le:7.0003926753997803e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.5920056152343750e+02,
                      le:9.6545183658599854e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.7392498779296875e+02,
                      le:9.6212661266326904e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:3.4721054077148438e+02,
                      le:3.1944446265697479e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4.4335714721679688e+02,
                      le:7.2186726331710815e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.1859649658203125e+02,
                      le:5.0241824239492416e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.4343576049804688e+02,
                      le:5.0750637054443359e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:179., le:6.1025604605674744e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:9.4250000000000000e+01,
                      le:4.9026347696781158e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8., le:5.6917071342468262e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:2.0039462890625000e+03,
                      le:6.8639671802520752e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:201, quality:596., le:3.3715442987158895e-04 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8210136718750000e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.1559454345703125e+02,
                      le:3.9649713784456253e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.6803118896484375e+02,
                      le:7.5893551111221313e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:5.2153039550781250e+02,
                      le:2.7472528163343668e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:543., le:6.1513930559158325e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:56, quality:5.2115943908691406e+01,
                      le:6.5745110623538494e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:29, quality:4.3656109619140625e+02,
                      le:6.6587992012500763e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.6628634643554688e+02,
                      le:7.9899036884307861e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.1919999694824219e+02,
                      le:9.0131056308746338e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.2801574707031250e+02,
                      le:7.6325345039367676e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:127., le:4.7635346651077271e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.6081926269531250e+03,
                      le:9.7772818803787231e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:264., le:1.3003082014620304e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.4713508300781250e+03,
                      le:1.9312475342303514e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:8.2807977294921875e+02,
                      le:1.0128120629815385e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:627., le:1.3919913768768311e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:1.2468251953125000e+03,
                      le:3.0997160077095032e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.7571750488281250e+03,
                      le:7.5654262304306030e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.2150598144531250e+02,
                      le:1.3150204904377460e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:4.0764514160156250e+02,
                      le:1.8613018095493317e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.7594512939453125e+02,
                      le:1.2185792624950409e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.0322448730468750e+02,
                      le:4.0379520505666733e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.8900695800781250e+02,
                      le:6.2752768397331238e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:2.8602127075195312e+02,
                      le:9.1575091937556863e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:94., le:2.7472528163343668e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:86, quality:37., le:1.3888889225199819e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:283., le:3.0667396262288094e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:7, quality:3.5255477905273438e+02,
                      le:1.0504808425903320e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:49, quality:266., le:7.1724579902365804e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:38, quality:2.9681362915039062e+02,
                      le:5.2593278884887695e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:38, quality:1.8496472167968750e+02,
                      le:2.4184140563011169e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:162., le:6.5790988504886627e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:63., le:8.1540197134017944e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:124., le:8.1439748406410217e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6627749023437500e+03,
                      le:4.5636001974344254e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:132, quality:1.7501904296875000e+02,
                      le:6.0459494125097990e-04 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:105., le:7.4625909328460693e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.8240375976562500e+03,
                      le:4.8126688599586487e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.6361359863281250e+03,
                      le:6.1428570747375488e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:19., le:8.2584691047668457e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1629., le:5.1640498638153076e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.4611618652343750e+03,
                      le:3.9087176322937012e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.2818507080078125e+03,
                      le:3.2145243138074875e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:84, quality:1.1321085205078125e+03,
                      le:4.7807563096284866e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.3383551025390625e+03,
                      le:5.5561729823239148e-05 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.3551271972656250e+03,
                      le:6.6206443309783936e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.3290637207031250e+03,
                      le:8.1940889358520508e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:50., le:3.6329588294029236e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.3313717041015625e+03,
                      le:7.0942050218582153e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:4.2481285095214844e+01,
                      le:2.6387175917625427e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.9142856597900391e+01,
                      le:7.1639883518218994e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:7., le:9.2978574335575104e-02 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:31., le:1.3718097470700741e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:8., le:3.2588257454335690e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.3232500000000000e+03,
                      le:6.0859858989715576e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:8., le:7.2183573246002197e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:86., le:5.9345107525587082e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:3.2596893310546875e+02,
                      le:1.5958710908889771e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:2.6502072143554688e+02,
                      le:3.1629478931427002e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:2.4246440124511719e+02,
                      le:1.3575956225395203e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:2.4785437011718750e+02,
                      le:8.1331737339496613e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.1935066223144531e+01,
                      le:4.7960989177227020e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.6756095886230469e+01,
                      le:3.5953205078840256e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:41., le:6.9299894571304321e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:175., le:4.2795427143573761e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:30, quality:1.8333332824707031e+02,
                      le:3.7255562841892242e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:6., le:9.8989892005920410e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:45, quality:5.3802746582031250e+02,
                      le:5.0403225031914189e-05 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.6281481933593750e+02,
                      le:7.6438653469085693e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.8009143066406250e+02,
                      le:1.0519126057624817e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.0180072021484375e+02,
                      le:9.9862587451934814e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:3.5478195190429688e+02,
                      le:2.7644047513604164e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.5810443115234375e+02,
                      le:6.2961018085479736e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.4700813293457031e+02,
                      le:6.3370205461978912e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:2.4400846862792969e+02,
                      le:4.2613637633621693e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:2.3439999389648438e+02,
                      le:1.9906214438378811e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5., le:4.0632769465446472e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.6439102172851562e+02,
                      le:9.0494722127914429e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.5751196289062500e+02,
                      le:3.3139482140541077e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.3982121276855469e+02,
                      le:5.9420656412839890e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:44., le:5.0957196950912476e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.6301679992675781e+02,
                      le:9.8206591606140137e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:119., le:6.0125088691711426e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:2.2666666030883789e+01,
                      le:7.8435432910919189e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:3., le:4.7495162487030029e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:3.3857143402099609e+01,
                      le:2.7358305454254150e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:42., le:6.1196736060082912e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.4684210777282715e+01,
                      le:8.5795319080352783e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5470588684082031e+01,
                      le:1.9895328208804131e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:17., le:1.1055948734283447e+00 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.5312281494140625e+03,
                      le:6.3327306509017944e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:200, quality:629., le:6.4620358170941472e-04 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2.1173466796875000e+03,
                      le:4.5378968119621277e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:6.4691442871093750e+02,
                      le:4.7868826985359192e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.9458926391601562e+02,
                      le:5.6126677989959717e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.3101965332031250e+02,
                      le:4.4748514890670776e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:1.8001515197753906e+02,
                      le:1.2019231216982007e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.0995648956298828e+02,
                      le:6.8470418453216553e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.3666664123535156e+01,
                      le:2.9440956190228462e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3., le:7.5880490243434906e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:57., le:4.5312881469726562e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.1878149414062500e+02,
                      le:8.1444853544235229e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.3242669677734375e+02,
                      le:6.0666393488645554e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:166, quality:75., le:9.7465887665748596e-04 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8.8025314331054688e+01,
                      le:4.9162335693836212e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:79., le:8.8610124588012695e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.5903225708007812e+02,
                      le:5.2277612686157227e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:2.4666667175292969e+02,
                      le:7.6861047744750977e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3., le:4.4319832324981689e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6842340087890625e+03,
                      le:8.3754718303680420e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.7412214355468750e+03,
                      le:1.0128120629815385e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:153, quality:1.6380908203125000e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:168, quality:1.5705551757812500e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.6432786865234375e+03,
                      le:7.1450245380401611e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:6.3871662139892578e+01,
                      le:1.0170888155698776e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:5.7162162780761719e+01,
                      le:3.1042689457535744e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.5055557250976562e+01,
                      le:2.4671051651239395e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.4285713195800781e+01,
                      le:4.2099392414093018e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:7., le:5.4358556866645813e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:5.2329059600830078e+01,
                      le:2.5769612193107605e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:24, quality:4.3020408630371094e+01,
                      le:4.9585917592048645e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:49., le:7.3670578002929688e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:18., le:8.2133328914642334e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.6260220947265625e+03,
                      le:6.9584631919860840e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:1.6190159912109375e+03,
                      le:1.4805720187723637e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6240012207031250e+03,
                      le:7.1664476394653320e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:1.6210092773437500e+03,
                      le:1.8761726096272469e-04 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:217., le:6.9209441542625427e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:8.3694165039062500e+02,
                      le:6.3042509555816650e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.7061367797851562e+02,
                      le:7.4552381038665771e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.8457145690917969e+01,
                      le:6.7596234381198883e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:161, quality:3.9333332061767578e+01,
                      le:4.8732943832874298e-04 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:17, quality:69., le:3.1861785799264908e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.6478076171875000e+02,
                      le:8.9253616333007812e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.6845620727539062e+02,
                      le:2.1447554230690002e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:289., le:1.1206451654434204e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.5463059082031250e+03,
                      le:8.1944443285465240e-02 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:19, quality:5.7592095947265625e+02,
                      le:7.5637012720108032e-02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:49, quality:215., le:2.8611940797418356e-03 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2.1218366699218750e+03,
                      le:4.5475557446479797e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:4.8549868774414062e+02,
                      le:9.0744101908057928e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.2694152832031250e+02,
                      le:7.5370371341705322e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.4443133544921875e+02,
                      le:5.5947160720825195e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:71, quality:3.5410543823242188e+02,
                      le:9.4444446265697479e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:183, quality:3.4039724731445312e+02,
                      le:3.7664782721549273e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.3769393920898438e+02,
                      le:4.1167564690113068e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:3.3955865478515625e+02,
                      le:2.1360926330089569e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:358., le:6.0984246432781219e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.8912631225585938e+02,
                      le:1.0312500000000000e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:95., le:6.8000000715255737e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:1.6464472961425781e+02,
                      le:5.8226678520441055e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:1.4658522033691406e+02,
                      le:6.2786537408828735e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.4000000953674316e+00,
                      le:7.1509945392608643e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5., le:5.7150650024414062e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.4303225708007812e+02,
                      le:9.3497979640960693e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:6.0666667938232422e+01,
                      le:6.2184280157089233e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:3., le:5.0000000000000000e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:1.8301092529296875e+02,
                      le:9.5177137851715088e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:183., le:5.0000000000000000e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.7105932617187500e+03,
                      le:7.5370550155639648e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.2509423828125000e+02,
                      le:-2.2797092795372009e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.8251950073242188e+02,
                      le:9.6026313304901123e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:2.1886801147460938e+02,
                      le:6.1231672763824463e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:91., le:2.5769612193107605e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.6808749389648438e+02,
                      le:8.5070145130157471e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:28., le:1.5987575054168701e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:1.5801266479492188e+02,
                      le:8.3664596080780029e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:1.5607142639160156e+02,
                      le:1.1617441475391388e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:28., le:7.9790711402893066e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.9530767822265625e+02,
                      le:6.5138888359069824e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:26., le:-5.2389377355575562e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:4.5740158081054688e+02,
                      le:4.9848943948745728e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.1996253967285156e+02,
                      le:3.3777105808258057e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.1449945068359375e+02,
                      le:3.2200360298156738e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:3.3222221374511719e+01,
                      le:1.3666339218616486e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:9., le:5.6373182684183121e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:312., le:1.0504808425903320e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:216, quality:1.6166867675781250e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.6878894042968750e+03,
                      le:1.4714491367340088e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.5802093505859375e+03,
                      le:9.7752523422241211e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:8.3114753723144531e+01,
                      le:4.8238806426525116e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5.6036365509033203e+01,
                      le:4.7472637146711349e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:55., le:4.5627713203430176e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:169, quality:5., le:1.0662358254194260e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.7280012207031250e+03,
                      le:6.6388630867004395e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:1.6260799560546875e+03,
                      le:8.0823910236358643e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:25., le:8.9280450344085693e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8563619384765625e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.0104760742187500e+02,
                      le:4.8948027193546295e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:3.8204800415039062e+02,
                      le:4.7842401266098022e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:375., le:2.8858497738838196e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:6.7172302246093750e+02,
                      le:8.1944443285465240e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:5.0950323486328125e+02,
                      le:9.0744101908057928e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.8108425903320312e+02,
                      le:4.9812093377113342e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.5625180053710938e+02,
                      le:8.8890947401523590e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6.9190475463867188e+01,
                      le:-5.0493514537811279e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:42., le:3.0736303329467773e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:3.2505471801757812e+02,
                      le:3.3333335071802139e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:329., le:5.8269906789064407e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.5546926879882812e+02,
                      le:5.0552785396575928e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:92., le:5.7736087590456009e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:2085., le:1.2681461870670319e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.4210631103515625e+03,
                      le:1.1987533071078360e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:1.3347069091796875e+03,
                      le:9.5535367727279663e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.7217812500000000e+03,
                      le:8.3596181869506836e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.5207142333984375e+03,
                      le:1.2660150241572410e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7816530761718750e+03,
                      le:7.0451152324676514e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:28, quality:2.0045429992675781e+02,
                      le:1.1147012002766132e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.4933334350585938e+01,
                      le:8.8380861282348633e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:4.9636363983154297e+01,
                      le:6.1245495080947876e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:44., le:5.9037499129772186e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:201, quality:1.8419999694824219e+02,
                      le:1.6857721493579447e-04 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:200, quality:10., le:3.6075521260499954e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:132, quality:1.6690583496093750e+03,
                      le:2.6737968437373638e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.6700297851562500e+03,
                      le:9.6871387958526611e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:1.6676821289062500e+03,
                      le:3.4695965051651001e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:47., le:9.5866936445236206e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1630., le:3.9938822388648987e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:4.1939489746093750e+02,
                      le:4.3180856108665466e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:33, quality:2.9236511230468750e+02,
                      le:1.9931732118129730e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:3.0946078491210938e+02,
                      le:7.6214402914047241e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.8996228027343750e+02,
                      le:5.1094282418489456e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:289., le:5.1231437921524048e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:1.4166666984558105e+01,
                      le:3.2038833945989609e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.0250000000000000e+01,
                      le:2.4299011565744877e-03 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:8., le:-6.3518190383911133e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:48, quality:3.5959999084472656e+01,
                      le:9.6466724062338471e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.6198413848876953e+01,
                      le:7.8788053989410400e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:3.4666667938232422e+01,
                      le:3.1509973108768463e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3., le:8.9262211322784424e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:14., le:8.1627197563648224e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:2.7628472900390625e+02,
                      le:4.9180328845977783e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:2.5148286437988281e+02,
                      le:2.3492086678743362e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:3.9866664886474609e+01,
                      le:5.7186537981033325e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:2.4461538314819336e+01,
                      le:1.6811330616474152e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.1199999809265137e+01,
                      le:2.0338602364063263e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.5337500000000000e+02,
                      le:5.9565401077270508e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.6923864746093750e+02,
                      le:5.0360843539237976e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:1.4752632141113281e+02,
                      le:5.0552785396575928e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:9.4220184326171875e+01,
                      le:3.0146777629852295e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:109., le:8.8643515110015869e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 5.
               norm_class_idx: 5
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:199., le:-5.8637410402297974e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6579367675781250e+03,
                      le:7.5654262304306030e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:6.5551348876953125e+02,
                      le:2.1784199774265289e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:5.3140722656250000e+02,
                      le:9.8748153448104858e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.3332168579101562e+02,
                      le:5.7733309268951416e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.8199093627929688e+02,
                      le:5.8382356166839600e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.1600000381469727e+01,
                      le:3.1884670257568359e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:5., le:3.3027093857526779e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:3.8873056030273438e+02,
                      le:1.8052032589912415e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.7123504638671875e+02,
                      le:4.1392214596271515e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.2110873413085938e+02,
                      le:3.1624525785446167e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.6537036895751953e+01,
                      le:6.9299894571304321e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:9., le:2.2123893722891808e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:34, quality:5., le:4.8732943832874298e-04 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:5.2054054260253906e+01,
                      le:7.5528700836002827e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:37., le:8.5876727104187012e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.6829507446289062e+02,
                      le:5.5456584692001343e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:61., le:5.5542051792144775e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:6.9561111450195312e+01,
                      le:8.8490986824035645e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:72., le:1.3070283830165863e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:15., le:6.3437515497207642e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:6.7355140686035156e+01,
                      le:5.7273771381005645e-04 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:1.0123376464843750e+02,
                      le:4.7640648484230042e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:117, quality:77., le:3.4136544913053513e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.8601098632812500e+02,
                      le:3.5235907882452011e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:295., le:4.9999997019767761e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:184, quality:1.5713652343750000e+03,
                      le:1.1308562243357301e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.5960407714843750e+03,
                      le:8.5599076747894287e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.7136444091796875e+03,
                      le:9.0621426701545715e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1665., le:4.9204546213150024e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.7926026916503906e+02,
                      le:7.1682333946228027e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:6.5307693481445312e+01,
                      le:4.2422991245985031e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:25, quality:7.9090909957885742e+00,
                      le:8.7719298899173737e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:11., le:3.4465229511260986e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8304927978515625e+03,
                      le:8.5599076747894287e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.5790532226562500e+03,
                      le:4.9204546213150024e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.7479658203125000e+03,
                      le:1.2738852819893509e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6638148193359375e+03,
                      le:8.9432671666145325e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:3.9629631042480469e+01,
                      le:1.4767025411128998e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:2.2200000762939453e+01,
                      le:1.6720257699489594e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:10., le:6.0324527323246002e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.0333062744140625e+02,
                      le:7.9711484909057617e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:7.5063061523437500e+02,
                      le:6.3316833972930908e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:30, quality:427., le:3.7761293351650238e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.4291088867187500e+02,
                      le:8.7968254089355469e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:2.3876728820800781e+02,
                      le:8.8261586427688599e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:1.5162405395507812e+02,
                      le:2.2781962528824806e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.5000000000000000e+00,
                      le:3.4025155007839203e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4., le:3.5545840859413147e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:152., le:5.4125018417835236e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:5.1438201904296875e+02,
                      le:1.4245014172047377e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.3528204345703125e+02,
                      le:8.2421791553497314e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.3301834106445312e+02,
                      le:5.7013368606567383e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4.3400460815429688e+02,
                      le:2.2496424615383148e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4.3339999389648438e+02,
                      le:2.2991519421339035e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5., le:3.6813187599182129e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.4962456054687500e+03,
                      le:7.1148848533630371e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.9180700683593750e+02,
                      le:4.1243217885494232e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.3571875000000000e+02,
                      le:4.0626853704452515e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.1442675781250000e+02,
                      le:8.8800936937332153e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:299., le:6.1726257205009460e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.9711111068725586e+01,
                      le:6.5672349929809570e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.1754011154174805e+01,
                      le:7.8879964351654053e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.0258064270019531e+01,
                      le:2.1361769735813141e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:31., le:9.0561527013778687e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:11., le:6.8953883647918701e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:2.8021343994140625e+02,
                      le:1.5144509077072144e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:11, quality:2.6020736694335938e+02,
                      le:6.5140163898468018e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:11, quality:1.6456646728515625e+02,
                      le:5.6484806537628174e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:180, quality:1.6904762268066406e+02,
                      le:6.2176166102290154e-03 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:181, quality:168., le:1.2166488915681839e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:1.9265470886230469e+02,
                      le:5.5638570338487625e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:2.1524427795410156e+02,
                      le:9.7946971654891968e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:131., le:4.1838473081588745e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.2479720306396484e+02,
                      le:3.2509386539459229e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3366667175292969e+02,
                      le:1.0312500000000000e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:21., le:8.7962961196899414e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.5902689208984375e+03,
                      le:5.6209363043308258e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:4.0116183471679688e+02,
                      le:9.3699516728520393e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.6373333740234375e+02,
                      le:7.1673405170440674e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:8.3999996185302734e+00,
                      le:8.5348063707351685e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:5., le:7.3174607753753662e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:10., le:6.4134860038757324e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:17, quality:200., le:3.7884533405303955e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1726., le:1.2701490521430969e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:184, quality:1.2072609863281250e+03,
                      le:9.6930534346029162e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.4394724121093750e+03,
                      le:9.8044896125793457e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.9067614746093750e+02,
                      le:6.4265117049217224e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:4.9637011718750000e+02,
                      le:4.5007866621017456e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:2.5946011352539062e+02,
                      le:3.8277029991149902e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.0140000152587891e+02,
                      le:3.6810961365699768e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:8.1844444274902344e+01,
                      le:7.1678572893142700e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:23, quality:3.2200000762939453e+01,
                      le:1.4749262481927872e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:40., le:1.9417476141825318e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:1.8612666320800781e+02,
                      le:3.0450540781021118e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:6.3458644866943359e+01,
                      le:5.7186043262481689e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:14., le:1.9096007943153381e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:5.4599998474121094e+01,
                      le:7.8753459453582764e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:5., le:1.5105741098523140e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:143., le:9.8666667938232422e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.5776522827148438e+02,
                      le:4.3280053883790970e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6.6363639831542969e+01,
                      le:4.9191825091838837e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:22., le:5.5399060249328613e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.2202462768554688e+02,
                      le:4.3127976357936859e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.2116665649414062e+02,
                      le:1.6525631770491600e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:48., le:4.8018351197242737e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:165, quality:2.4357894897460938e+02,
                      le:7.5892857275903225e-03 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:39, quality:2.4535609436035156e+02,
                      le:1.6668518946971744e-04 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:50, quality:1.5764285278320312e+02,
                      le:6.6181339207105339e-05 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:112., le:3.4734074026346207e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.4357747802734375e+03,
                      le:3.8775831460952759e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:52, quality:1.3478026123046875e+03,
                      le:1.7433751781936735e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:47, quality:6.8673406982421875e+02,
                      le:2.3041474632918835e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:5.9347576904296875e+02,
                      le:9.3944855034351349e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:6.1393255615234375e+02,
                      le:9.0423280000686646e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:116, quality:6.6960998535156250e+02,
                      le:7.1342200040817261e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:6.4315051269531250e+02,
                      le:8.3849751949310303e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:80, quality:6.3909552001953125e+02,
                      le:5.6652333587408066e-03 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:6.3757751464843750e+02,
                      le:6.5266638994216919e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:4., le:8.2250082492828369e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:645., le:6.0255862772464752e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:22., le:2.8334360569715500e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:8.4513110351562500e+02,
                      le:1.9604425132274628e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:52, quality:7.6604821777343750e+02,
                      le:1.4589802920818329e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:166., le:5.8046270161867142e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:9.7842102050781250e+01,
                      le:1.2094309926033020e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:38., le:7.1514213085174561e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:2.1698039245605469e+02,
                      le:4.8023736476898193e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:66, quality:1.5815789794921875e+02,
                      le:6.3730082474648952e-03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5237948608398438e+02,
                      le:4.9801707267761230e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:60., le:7.6636052131652832e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:22, quality:130., le:4.6405777335166931e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.4765734863281250e+03,
                      le:1.0128120629815385e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:2.0434466552734375e+03,
                      le:7.2361558675765991e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.5890856933593750e+02,
                      le:7.1850198507308960e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:4.7827124023437500e+02,
                      le:9.1808032989501953e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.1554504394531250e+02,
                      le:4.8933148384094238e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.6219412231445312e+02,
                      le:7.8788053989410400e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:3.2286730957031250e+02,
                      le:5.7254850864410400e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.7623016357421875e+02,
                      le:7.6040083169937134e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:2.6428571701049805e+01,
                      le:2.6269701775163412e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:1.0800000190734863e+01,
                      le:6.6481992602348328e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:3., le:4.4170984625816345e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4., le:6.0005253553390503e-01 }
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.6045455932617188e+02,
                      le:7.8073930740356445e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:7.6129035949707031e+01,
                      le:1.5759402513504028e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:31., le:9.7823774814605713e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:103., le:3.8755017518997192e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.2290322875976562e+02,
                      le:5.6745629757642746e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:62., le:8.4166741371154785e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3114515686035156e+02,
                      le:8.5954988002777100e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:1.1850000000000000e+02,
                      le:1.1950278654694557e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:36., le:6.9625002145767212e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.8524243164062500e+02,
                      le:8.8390123844146729e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:33., le:3.3793398737907410e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:216, quality:4.3144366455078125e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:2.4812681579589844e+02,
                      le:6.8158054351806641e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:8., le:9.4949495792388916e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:183, quality:2.5662454223632812e+02,
                      le:4.6468400396406651e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.5943087768554688e+02,
                      le:1.0556249618530273e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.5514285278320312e+02,
                      le:4.0575271844863892e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:56., le:2.4344567209482193e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8., le:7.6010096073150635e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:4., le:3.8948547840118408e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:44, quality:1673., le:2.0526777952909470e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:29, quality:1.2607510986328125e+03,
                      le:6.6587992012500763e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.8756871337890625e+03,
                      le:7.0080853998661041e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:180, quality:5.1725268554687500e+02,
                      le:3.6297640763223171e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.8034716796875000e+02,
                      le:7.1850198507308960e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.5496398925781250e+02,
                      le:4.8933148384094238e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.0565933227539062e+02,
                      le:7.2217011451721191e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.6381909179687500e+02,
                      le:2.5372689589858055e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.4696127319335938e+02,
                      le:9.0753614902496338e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:3.3628134155273438e+02,
                      le:4.0160641074180603e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.3496939086914062e+02,
                      le:1.7022144794464111e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:1.5581318664550781e+02,
                      le:5.6757569313049316e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.5796511840820312e+02,
                      le:8.9890372753143311e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:15., le:4.0091373026371002e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:70., le:1.8023256212472916e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:24, quality:7.2223304748535156e+01,
                      le:4.8410174250602722e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:34, quality:6.8795455932617188e+01,
                      le:1.8184459768235683e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.8666664123535156e+01,
                      le:4.9310311675071716e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:21., le:4.9399036169052124e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:1.4701600646972656e+02,
                      le:2.0484533905982971e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:1.2366666412353516e+02,
                      le:9.7208368778228760e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3., le:7.0867657661437988e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.5090277099609375e+02,
                      le:3.5445310175418854e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:8.2500000000000000e+00,
                      le:3.3333331346511841e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:8., le:6.3726377487182617e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:2.5100799560546875e+02,
                      le:5.0000000000000000e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.4802816772460938e+02,
                      le:9.7190654277801514e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:6.9166664123535156e+01,
                      le:2.8355387039482594e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:12., le:-7.5186192989349365e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:2105., le:6.1196736060082912e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.5670070800781250e+03,
                      le:1.4766319654881954e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2.0549699707031250e+03,
                      le:5.0172165036201477e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:216, quality:6.3705902099609375e+02,
                      le:3.2310179085470736e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:5.5471228027343750e+02,
                      le:4.2735044844448566e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:4.9914343261718750e+02,
                      le:8.0631512403488159e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:173, quality:186., le:1.1308562243357301e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:5.7412219238281250e+02,
                      le:2.8882354497909546e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:401., le:4.2941175401210785e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.8754167175292969e+02,
                      le:9.9862205982208252e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.9409091949462891e+01,
                      le:5.6889688968658447e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:44., le:8.8332390785217285e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.7942214965820312e+02,
                      le:4.0772604942321777e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.1070298767089844e+02,
                      le:5.3945100307464600e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.0143363189697266e+02,
                      le:6.1050063231959939e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:9.8624221801757812e+01,
                      le:5.2746689319610596e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:88., le:6.6862750053405762e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:21., le:7.8788053989410400e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.9666666030883789e+01,
                      le:7.0757901668548584e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3., le:2.4220778048038483e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1654., le:2.9244861006736755e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:455., le:6.8016253411769867e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8040898437500000e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:168, quality:6.6625372314453125e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.2940222167968750e+02,
                      le:3.9594374597072601e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4.9761929321289062e+02,
                      le:1.6556869447231293e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.3312109375000000e+02,
                      le:4.7114565968513489e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.1033334350585938e+02,
                      le:6.1428114771842957e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:6., le:5.0000000000000000e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:46., le:7.1985149383544922e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.8638824462890625e+02,
                      le:4.3434686958789825e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.0848703002929688e+02,
                      le:4.2305327951908112e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.1330400085449219e+02,
                      le:7.2079080343246460e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.1645604705810547e+02,
                      le:6.7121315002441406e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:13., le:5.4287351667881012e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:1.1001802062988281e+02,
                      le:5.3925240039825439e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.0904081726074219e+02,
                      le:3.7849858403205872e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:49., le:4.6499473974108696e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.1606837463378906e+02,
                      le:9.1034102439880371e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:117., le:1.1703599989414215e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.5168317871093750e+03,
                      le:1.1191942030563951e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1118., le:4.8126688599586487e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6869138183593750e+03,
                      le:7.5651085376739502e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.4197888183593750e+02,
                      le:3.9680242538452148e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:3.7181396484375000e+02,
                      le:1.4544832520186901e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.2427917480468750e+02,
                      le:2.3455199599266052e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.8975692749023438e+01,
                      le:9.7310340404510498e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.8095237731933594e+01,
                      le:2.1442806720733643e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:164, quality:4.0162792205810547e+01,
                      le:2.7427317108958960e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.9333332061767578e+01,
                      le:8.3667606115341187e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:4.6666665077209473e+00,
                      le:6.8719106912612915e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:3., le:6.0324132442474365e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:21., le:4.8275861889123917e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:64., le:7.3237806558609009e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:1.5394869995117188e+02,
                      le:6.8775791442021728e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:6.3929576873779297e+01,
                      le:7.0422532735392451e-04 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:3.3573448181152344e+01,
                      le:3.3825951814651489e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.6898616790771484e+01,
                      le:9.6916997432708740e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:31., le:7.5186736881732941e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:28., le:2.4942165613174438e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:12., le:1.3007840514183044e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:138., le:6.4825755357742310e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:4.6223205566406250e+02,
                      le:1.4229843020439148e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.8519445800781250e+02,
                      le:8.6793982982635498e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1007691955566406e+02,
                      le:4.9888350069522858e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:91., le:9.2124998569488525e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:4.6221633911132812e+02,
                      le:3.2193157821893692e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4.4115930175781250e+02,
                      le:2.2496424615383148e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.4035122680664062e+02,
                      le:7.0203161239624023e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:1.9362608337402344e+02,
                      le:9.1575091937556863e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.1328571319580078e+02,
                      le:7.1251153945922852e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:39, quality:5.3333334922790527e+00,
                      le:1.9536020234227180e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:6., le:1.6705068945884705e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.7010552978515625e+03,
                      le:8.3612573146820068e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:65, quality:3.2479446411132812e+02,
                      le:2.2956840984988958e-04 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:169, quality:2.3514285278320312e+02,
                      le:2.2617124486714602e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:65., le:-4.1613042354583740e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:10., le:2.6665970683097839e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.5736676025390625e+03,
                      le:8.8387268781661987e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.4849171142578125e+03,
                      le:8.5923755168914795e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:25, quality:1.4830053710937500e+03,
                      le:1.0288065532222390e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1479., le:6.3566394150257111e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:23., le:6.1506886035203934e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:2.1742666625976562e+02,
                      le:8.4161490201950073e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:75., le:7.6420450210571289e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.5346970214843750e+03,
                      le:1.0360688902437687e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.5804852294921875e+03,
                      le:7.1011072397232056e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.5449395751953125e+02,
                      le:8.7354862689971924e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:25, quality:2.0708778381347656e+02,
                      le:1.0040160268545151e-03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:2.1821914672851562e+02,
                      le:1.4714649319648743e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:70, quality:1.0553191375732422e+02,
                      le:6.4895865507423878e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.1326087188720703e+02,
                      le:4.9529781937599182e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:8.8689140319824219e+01,
                      le:2.6591759920120239e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:183, quality:8.7040817260742188e+01,
                      le:9.3634113669395447e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:181, quality:4.7200000762939453e+01,
                      le:4.5844316482543945e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3., le:6.3281899690628052e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:49., le:6.8056643009185791e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:85, quality:1.2820155334472656e+02,
                      le:1.3805742561817169e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:1.2568254089355469e+02,
                      le:4.2474192380905151e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:126., le:6.9778138399124146e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:6.3136363983154297e+01,
                      le:9.9005031585693359e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:44., le:-5.0571709871292114e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:5.8442944335937500e+02,
                      le:1.1642266064882278e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:110., le:7.5760759413242340e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6., le:8.3580553531646729e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:4.8856927490234375e+02,
                      le:2.7716729789972305e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.0464505004882812e+02,
                      le:2.9196140170097351e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.1018991088867188e+02,
                      le:8.4356522560119629e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.0609729003906250e+02,
                      le:9.0607297420501709e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:29, quality:1.4643359375000000e+03,
                      le:7.1308158338069916e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.5405394287109375e+03,
                      le:3.3603852987289429e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.4730982666015625e+03,
                      le:9.5091110467910767e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.4818979492187500e+03,
                      le:9.5584416389465332e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:3.7302776336669922e+01,
                      le:1.4795918762683868e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.0195487976074219e+01,
                      le:8.7228262424468994e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:38., le:5.8290153741836548e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7., le:8.8097804784774780e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:1.0793650627136230e+01,
                      le:7.0958234369754791e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:7., le:7.1688032150268555e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:9., le:7.1153253316879272e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:67, quality:1.4635482177734375e+03,
                      le:3.4435262205079198e-04 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.4964545898437500e+03,
                      le:6.1113886535167694e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:22., le:1.9455781579017639e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:163., le:2.5065300986170769e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:444., le:1.0862753726541996e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.3137802734375000e+03,
                      le:2.5100402534008026e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:152, quality:1.3207272949218750e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.5065106201171875e+03,
                      le:7.5049579143524170e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.0825915527343750e+02,
                      le:4.1614212095737457e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.3574691772460938e+02,
                      le:9.5390796661376953e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:38., le:1.2539184652268887e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:4.1274246215820312e+02,
                      le:6.2266498571261764e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:4.0933178710937500e+02,
                      le:9.2936801956966519e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:217., le:1.0514888763427734e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:7., le:6.9895833730697632e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:49, quality:3.4265454101562500e+02,
                      le:4.9519658205099404e-05 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:2.5867135620117188e+02,
                      le:7.0069289207458496e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.3977777099609375e+02,
                      le:1.0312500000000000e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:15., le:7.2262930870056152e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:8., le:1.8676627427339554e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.5047682189941406e+02,
                      le:1.8767951056361198e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:151., le:9.2741936445236206e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:22., le:4.6287846565246582e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:3.4801998901367188e+02,
                      le:1.3209733366966248e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:100., le:7.6138809323310852e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.2334116210937500e+03,
                      le:9.3886315822601318e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.3482255859375000e+03,
                      le:3.8366202265024185e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:184, quality:1.2780130615234375e+03,
                      le:1.1308562243357301e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.2908431396484375e+03,
                      le:5.6335586123168468e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:1.2815594482421875e+03,
                      le:2.6968294382095337e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:4.6139602661132812e+02,
                      le:8.7579500675201416e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:8.5061538696289062e+01,
                      le:8.8791167736053467e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:6.1137931823730469e+01,
                      le:8.3568692207336426e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:84, quality:58., le:7.7567482367157936e-04 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:38, quality:1.2604969787597656e+02,
                      le:4.6250879764556885e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:8.3538421630859375e+01,
                      le:9.9909871816635132e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:85., le:1.3472491502761841e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:46, quality:4.2384616851806641e+01,
                      le:5.9672342613339424e-03 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:13., le:8.4174191951751709e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:100., le:1.4663191139698029e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:20., le:6.9178082048892975e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:3.8409677124023438e+02,
                      le:1.7088960856199265e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:2.6651495361328125e+02,
                      le:5.5369603633880615e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:301., le:4.3336111307144165e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:1.3224562072753906e+02,
                      le:3.6572706699371338e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:4.9211112976074219e+01,
                      le:1.2617993168532848e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:12., le:7.7999943494796753e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:45., le:3.1595285981893539e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8467474365234375e+03,
                      le:5.0223007798194885e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5.8932287597656250e+02,
                      le:4.2726150155067444e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:4.3730264282226562e+02,
                      le:1.1793214827775955e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:3.0365490722656250e+02,
                      le:8.8542330265045166e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.1778012084960938e+02,
                      le:3.6755546927452087e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.9460000610351562e+02,
                      le:4.2682997882366180e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:128, quality:5., le:9.7087380709126592e-04 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:6.8440856933593750e+01,
                      le:2.5830814242362976e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.3235290527343750e+01,
                      le:5.3346179425716400e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:68., le:6.1013914644718170e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:70, quality:3.8423284912109375e+02,
                      le:9.8611108958721161e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.5905471801757812e+02,
                      le:4.9812093377113342e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.2336410522460938e+02,
                      le:3.8183417171239853e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:3.7602111816406250e+02,
                      le:1.5061475336551666e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:3.7557144165039062e+02,
                      le:1.2483333349227905e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:14., le:1.5105741098523140e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:55., le:3.8172399997711182e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.3103558349609375e+02,
                      le:1.0312500000000000e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:93., le:7.0321089029312134e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:142., le:1.4957265555858612e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:2091., le:4.8165315389633179e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.2995206298828125e+03,
                      le:9.8055022954940796e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.5547098388671875e+03,
                      le:9.0609043836593628e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:3.8375054931640625e+02,
                      le:3.7645446136593819e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.5856680297851562e+02,
                      le:4.3005421757698059e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:3.4966665649414062e+02,
                      le:6.4766007661819458e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:23, quality:3.2239004516601562e+02,
                      le:1.6662841662764549e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5409524536132812e+02,
                      le:7.4276161193847656e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:21., le:5.9565439820289612e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:7., le:3.5483101010322571e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6804849243164062e+02,
                      le:5.9706136584281921e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:165., le:1.7916667461395264e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:10, quality:1.2467646789550781e+02,
                      le:7.0345616340637207e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:45, quality:5.7599998474121094e+01,
                      le:2.5477707386016846e-03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:3.7781955718994141e+01,
                      le:4.4449913501739502e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:38., le:6.5200334787368774e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:7., le:2.7759113907814026e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1769., le:1.0437419265508652e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:4.6267691040039062e+02,
                      le:2.0229264628142118e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.7788912963867188e+02,
                      le:1.1716352403163910e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:1.2457894897460938e+02,
                      le:6.8316876888275146e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:38., le:1.7676767706871033e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.2345227050781250e+02,
                      le:4.6502384543418884e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.8948059082031250e+02,
                      le:7.8097872436046600e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.7793020629882812e+02,
                      le:3.2402107119560242e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:51., le:1.5921404957771301e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.7690557861328125e+02,
                      le:5.7169377803802490e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.9822271728515625e+02,
                      le:8.3960217237472534e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.7899542236328125e+02,
                      le:8.3039063215255737e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.7625860595703125e+02,
                      le:9.9862819910049438e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:2.9067727661132812e+02,
                      le:7.5757573358714581e-04 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.9934019470214844e+02,
                      le:5.4322555661201477e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8210759277343750e+03,
                      le:5.0223007798194885e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:153, quality:5.8893731689453125e+02,
                      le:1.6155089542735368e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.8136529541015625e+02,
                      le:8.2106721401214600e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.8146594238281250e+02,
                      le:4.0855415165424347e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5.3118145751953125e+02,
                      le:6.3104110956192017e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.3055969238281250e+02,
                      le:7.4893164634704590e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.2820001220703125e+02,
                      le:9.9924468994140625e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:4., le:4.5558807253837585e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.1963217163085938e+02,
                      le:7.6896107196807861e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2766025543212891e+02,
                      le:6.9260913133621216e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.2085105895996094e+01,
                      le:7.5421595573425293e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:94., le:5.5401504039764404e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:78., le:4.3012268841266632e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.2878572082519531e+02,
                      le:4.8193976283073425e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:201, quality:4.7599998474121094e+01,
                      le:2.4717286229133606e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1600000381469727e+01,
                      le:4.9928028136491776e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2104., le:8.5280977189540863e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7872210693359375e+03,
                      le:7.0226177573204041e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:5.7767285156250000e+02,
                      le:1.4335663616657257e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.3941314697265625e+02,
                      le:4.3280053883790970e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:4.5518453979492188e+02,
                      le:8.9680886268615723e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:59., le:2.0648967474699020e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:4.0088919067382812e+02,
                      le:9.9607670307159424e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.2252316284179688e+02,
                      le:4.9506209790706635e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.6705714416503906e+02,
                      le:6.0239297151565552e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:35., le:3.1218567490577698e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.8068728637695312e+02,
                      le:6.7908048629760742e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:176., le:8.9026808738708496e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:133., le:2.1652989089488983e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.9760534667968750e+03,
                      le:8.5280977189540863e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:56, quality:1.7303778076171875e+03,
                      le:1.6155089542735368e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:204, quality:1678., le:4.8465267173014581e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8819177246093750e+03,
                      le:5.0211526453495026e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.2103497314453125e+02,
                      le:7.1850198507308960e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4.4101641845703125e+02,
                      le:7.2355335578322411e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:1.2646428680419922e+02,
                      le:7.7753782272338867e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.4500000000000000e+01,
                      le:3.9206013083457947e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.6016613769531250e+02,
                      le:8.3272343873977661e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.5147521972656250e+02,
                      le:1.0512499809265137e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.4555554199218750e+02,
                      le:7.6479697227478027e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:7.6666665077209473e+00,
                      le:5.9548005461692810e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3., le:8.1607139110565186e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.4747558593750000e+02,
                      le:7.9031556844711304e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:35., le:3.1361171603202820e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:141., le:4.9324743449687958e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.2887896728515625e+02,
                      le:4.4407483190298080e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:2.7704998779296875e+02,
                      le:2.2511843591928482e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:40., le:7.4622040987014771e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:14, quality:1.8354856872558594e+02,
                      le:-2.4013149738311768e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:20., le:1.1206451654434204e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:31, quality:1.7350000000000000e+02,
                      le:3.2310178503394127e-03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3., le:6.3532590866088867e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2136., le:8.5012927651405334e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8670576171875000e+03,
                      le:7.2198599576950073e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:200, quality:6.3113238525390625e+02,
                      le:6.4620358170941472e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.4516424560546875e+02,
                      le:8.0625903606414795e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:5.8407489013671875e+02,
                      le:8.7463212013244629e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:304., le:4.8817801475524902e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.3052365112304688e+02,
                      le:7.9616296291351318e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:3.6886981201171875e+02,
                      le:3.1040149927139282e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.9994253540039062e+02,
                      le:1.2510344386100769e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:3.1064516067504883e+01,
                      le:7.7353499829769135e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:2.9666666030883789e+01,
                      le:6.4338237047195435e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:3., le:3.5975790023803711e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.3861196899414062e+02,
                      le:7.8879964351654053e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:249., le:6.0965649783611298e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.7400001525878906e+01,
                      le:8.8872122764587402e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5., le:5.0000000000000000e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.9846518554687500e+03,
                      le:2.5320301574538462e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.7001123046875000e+03,
                      le:5.7603688910603523e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:84, quality:1.6671907958984375e+03,
                      le:7.7567482367157936e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1614., le:6.5007223747670650e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.7882145996093750e+03,
                      le:7.2072714567184448e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:6.3632873535156250e+02,
                      le:3.6654919385910034e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.7433764648437500e+02,
                      le:8.0063438415527344e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.1712829589843750e+02,
                      le:5.7733309268951416e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.6516522216796875e+02,
                      le:6.0624267905950546e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:4.9401617431640625e+02,
                      le:4.9849396944046021e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4.9121054077148438e+02,
                      le:1.0281613469123840e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:38., le:8.5858893394470215e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:90., le:7.2959375381469727e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.2535771179199219e+02,
                      le:2.5896389037370682e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.1943902587890625e+02,
                      le:4.9582019448280334e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:36., le:2.9252335429191589e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:18., le:2.6041667442768812e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:5.7439025878906250e+01,
                      le:4.7822141647338867e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:41., le:3.8052207231521606e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:2089., le:6.1196736060082912e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6372600097656250e+03,
                      le:8.3736240863800049e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.6245833740234375e+03,
                      le:1.2738852819893509e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:184, quality:1.6352777099609375e+03,
                      le:9.6930534346029162e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5245512695312500e+03,
                      le:9.2164054512977600e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.5211838378906250e+03,
                      le:4.9346405267715454e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.4783825683593750e+03,
                      le:-6.7952811717987061e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.4807290039062500e+03,
                      le:7.2459435462951660e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:48, quality:1.3150909423828125e+02,
                      le:1.9312475342303514e-04 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:55., le:9.5866936445236206e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:181, quality:5.2400001525878906e+01,
                      le:1.2166488915681839e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:3.6666667461395264e+00,
                      le:5.2390360832214355e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3., le:5.5050837993621826e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.5021925354003906e+02,
                      le:2.7780864911619574e-05 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:1.4283999633789062e+02,
                      le:1.7762368544936180e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.4225000000000000e+02,
                      le:1.3884523510932922e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:128., le:6.9322586059570312e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:5.1795605468750000e+02,
                      le:3.4480374306440353e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.3584594726562500e+02,
                      le:8.8150370121002197e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:4.2895669555664062e+02,
                      le:7.5740742683410645e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5.1673156738281250e+02,
                      le:6.3017439842224121e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:112, quality:2.9922830200195312e+02,
                      le:3.9745629765093327e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.1510534667968750e+02,
                      le:3.9721790701150894e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.9611764526367188e+02,
                      le:3.3783394843339920e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:1.5500000000000000e+01,
                      le:4.5372052118182182e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4., le:2.9295775294303894e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:21., le:1.5642179548740387e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:1.8617778015136719e+02,
                      le:1.5694935619831085e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:180., le:9.5165759325027466e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.4592308044433594e+02,
                      le:5.7254850864410400e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:273., le:6.0654703527688980e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.3776909179687500e+03,
                      le:1.2066591531038284e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:1.3734504394531250e+03,
                      le:1.6857721493579447e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.6413972167968750e+03,
                      le:8.0773085355758667e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.0793374633789062e+02,
                      le:4.0824841707944870e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:3.8859222412109375e+02,
                      le:2.8994652628898621e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.9628009033203125e+02,
                      le:3.3838710188865662e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.9944476318359375e+02,
                      le:9.3244946002960205e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:5., le:8.5154223442077637e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.0000500488281250e+02,
                      le:3.1451499462127686e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.9801525878906250e+02,
                      le:4.8207536339759827e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.2905000305175781e+02,
                      le:3.8817641139030457e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.8051280975341797e+01,
                      le:9.9924242496490479e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:39., le:1.2083332538604736e+00 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:1.8009239196777344e+02,
                      le:3.7530265748500824e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.5668350219726562e+02,
                      le:9.9554800987243652e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.1830000305175781e+02,
                      le:4.4415034353733063e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:60., le:4.6006988734006882e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.8304762268066406e+02,
                      le:5.3418524563312531e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:34, quality:1.1427160644531250e+02,
                      le:1.3718097470700741e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:34, quality:1.0854087829589844e+02,
                      le:5.7803466916084290e-04 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:159., le:9.0131056308746338e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.4457128906250000e+03,
                      le:9.7752523422241211e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:6.4735290527343750e+01,
                      le:1.7647059261798859e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:6.4123077392578125e+01,
                      le:9.2639410495758057e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:6.2333332061767578e+01,
                      le:8.6153626441955566e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:6., le:6.0216195881366730e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.4787697753906250e+03,
                      le:9.5490419864654541e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:47, quality:1.4956470947265625e+03,
                      le:2.7666268870234489e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:181, quality:1.4686004638671875e+03,
                      le:1.8411214649677277e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.3914035644531250e+03,
                      le:9.9948769807815552e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1244., le:9.0219789743423462e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:209., le:8.6571234464645386e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:128., le:8.3865249156951904e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:4, quality:4.1484671020507812e+02,
                      le:6.7573165893554688e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:405., le:5.0403225031914189e-05 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:64., le:7.7590048313140869e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.5616995239257812e+02,
                      le:9.8387098312377930e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:1.1208000183105469e+02,
                      le:4.8887342214584351e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:25., le:1.6650920733809471e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:1.1302083587646484e+02,
                      le:9.7325265407562256e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:9.4117645263671875e+01,
                      le:4.2792454361915588e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:17., le:6.8174540996551514e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
