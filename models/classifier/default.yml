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
                  - { var:0, quality:1.7564022216796875e+03,
                      le:7.0045977830886841e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5.6837133789062500e+02,
                      le:1.4227642118930817e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:7.5425128173828125e+02,
                      le:6.3068985939025879e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:3.7643362426757812e+02,
                      le:1.4440433122217655e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:226., le:3.2577010989189148e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.0121548461914062e+02,
                      le:9.0473139286041260e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.4068888854980469e+02,
                      le:3.4512370824813843e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.9523811340332031e+01,
                      le:6.1808037757873535e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.6384614944458008e+01,
                      le:8.3702844381332397e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.1181818008422852e+01,
                      le:6.8500000238418579e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9.6666669845581055e+00,
                      le:1.0733333826065063e+00 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:3., le:5.2106726169586182e-01 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.7757923889160156e+02,
                      le:9.4594156742095947e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.4588943481445312e+01,
                      le:9.9847245216369629e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:26., le:8.2880520820617676e-01 }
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
               splits:
                  - { var:16, quality:5.2722221374511719e+01,
                      le:8.9476084709167480e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:2.7470588684082031e+01,
                      le:3.2324075698852539e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:34., le:8.5180485248565674e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.4242535400390625e+02,
                      le:8.2290768623352051e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:10., le:9.9903845787048340e-01 }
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
                  - { var:52, quality:1.3445883178710938e+02,
                      le:4.2091839015483856e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:3.5818180084228516e+01,
                      le:4.7801146283745766e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.0100000381469727e+01,
                      le:3.8450784981250763e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.8666666030883789e+01,
                      le:1.9616315141320229e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3., le:9.4229769706726074e-01 }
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
                  - { var:37, quality:9.9095237731933594e+01,
                      le:5.5675005912780762e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.9333333969116211e+01,
                      le:6.2155002355575562e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6., le:8.8709986209869385e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:26., le:6.3041126728057861e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:2.0189699707031250e+03,
                      le:6.8667101860046387e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:29, quality:633., le:6.6380724310874939e-02 }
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
                  - { var:25, quality:1.2549426269531250e+03,
                      le:1.9615534984041005e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.3261342773437500e+03,
                      le:4.8007923364639282e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.2249431152343750e+03,
                      le:3.1450497772311792e-05 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.2890766601562500e+03,
                      le:5.5851614475250244e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:169, quality:1.2575267333984375e+03,
                      le:7.9953195527195930e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.4154498291015625e+03,
                      le:5.4978735744953156e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.9933334350585938e+01,
                      le:5.5242073535919189e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:1.6117647171020508e+01,
                      le:2.7656477689743042e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:17., le:8.2165694236755371e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.6444442749023438e+01,
                      le:3.5223010927438736e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:8.4385322570800781e+01,
                      le:9.9847346544265747e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:8.1300949096679688e+01,
                      le:8.8756930828094482e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.9857143402099609e+01,
                      le:6.9707536697387695e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.9105262756347656e+01,
                      le:6.2451595067977905e-01 }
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
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.9675674438476562e+01,
                      le:6.3675761222839355e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:74., le:6.1075523495674133e-02 }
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
               splits:
                  - { var:0, quality:10., le:6.0884863138198853e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1410., le:2.2104561328887939e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:110., le:6.9049400091171265e-01 }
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
                  - { var:9, quality:1.0517778015136719e+02,
                      le:8.8352763652801514e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:19, quality:45., le:7.5539305806159973e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:5.2751672363281250e+02,
                      le:3.3128475770354271e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.6805197143554688e+02,
                      le:8.8378190994262695e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.6533334350585938e+02,
                      le:-6.6600638628005981e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:1.3897012329101562e+02,
                      le:9.8619330674409866e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:181, quality:4.2190475463867188e+01,
                      le:1.1768901348114014e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:42., le:8.8462448120117188e-01 }
            -
               depth: 8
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
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.5146247863769531e+02,
                      le:6.2887728214263916e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.0890476226806641e+02,
                      le:2.7050560340285301e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:9.7702339172363281e+01,
                      le:2.1965617313981056e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:1.1166666984558105e+01,
                      le:1.3951700925827026e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:1.0666666984558105e+01,
                      le:1.4885112643241882e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3., le:4.7683753073215485e-02 }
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
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2285714149475098e+01,
                      le:6.0580694675445557e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.0848484992980957e+01,
                      le:9.5724987983703613e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:11., le:1.0870370864868164e+00 }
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
               splits:
                  - { var:37, quality:3., le:3.4399566054344177e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:4.5000000000000000e+00,
                      le:2.8152020648121834e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:4., le:1.5753600001335144e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.3159999847412109e+01,
                      le:6.0394346714019775e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.9454544067382812e+01,
                      le:9.9914669990539551e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:5.2153846740722656e+01,
                      le:1.5214712917804718e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:39., le:6.6944444179534912e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:2.2775903320312500e+02,
                      le:4.9235221743583679e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:2.1270129394531250e+02,
                      le:4.2149879038333893e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:86, quality:9.9098358154296875e+01,
                      le:3.8238251209259033e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:70, quality:8.6685188293457031e+01,
                      le:3.3761292695999146e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:9.7391304016113281e+01,
                      le:5.3511893749237061e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:84, quality:1.9444444656372070e+01,
                      le:1.8315018387511373e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:18., le:6.6965967416763306e-02 }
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
               splits:
                  - { var:0, quality:42., le:7.0751152932643890e-02 }
            -
               depth: 6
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
                  - { var:118, quality:296., le:5.1224943250417709e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:26, quality:3.0969271850585938e+02,
                      le:3.9062500582076609e-04 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.2969012451171875e+02,
                      le:8.7806445360183716e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:1.4970414733886719e+02,
                      le:4.1884016245603561e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:1.5139999389648438e+02,
                      le:1.6181230312213302e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.0200000762939453e+01,
                      le:6.9597780704498291e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:15., le:2.8988506644964218e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:114, quality:199., le:3.8850270211696625e-02 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.4439316406250000e+03,
                      le:1.0018032480729744e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:112, quality:1.2875485839843750e+03,
                      le:8.2101806765422225e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:73, quality:1.2884945068359375e+03,
                      le:2.0333468273747712e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.9026800537109375e+03,
                      le:5.0974510610103607e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.1128887939453125e+02,
                      le:6.2758392095565796e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:4.0243640136718750e+02,
                      le:1.7850793898105621e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.8236096191406250e+02,
                      le:2.1917280554771423e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.2215229797363281e+02,
                      le:7.8231292963027954e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:212., le:4.3887894600629807e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:14., le:-5.3454607725143433e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.0286799621582031e+02,
                      le:6.2402522563934326e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.3992089843750000e+02,
                      le:2.6197105646133423e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:6.7940338134765625e+01,
                      le:6.2973958253860474e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:11., le:6.1544609069824219e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:6.2666667938232422e+01,
                      le:5.8337855339050293e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:3., le:3.3002346754074097e-02 }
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
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8.4925254821777344e+01,
                      le:1.0518518686294556e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.3166667938232422e+01,
                      le:4.6144479513168335e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:12., le:1.7408050596714020e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:3.4508773803710938e+01,
                      le:8.4317033179104328e-04 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.9316238403320312e+01,
                      le:9.5156633853912354e-01 }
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
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.3233618164062500e+02,
                      le:1.0805405378341675e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2090908813476562e+02,
                      le:1.0703704357147217e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.5219512939453125e+01,
                      le:6.1032366752624512e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:3.2820514678955078e+01,
                      le:9.9774229526519775e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:21., le:8.1022405624389648e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:56., le:2.9180294275283813e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:1.5902745361328125e+03,
                      le:3.2637076219543815e-04 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.4532459716796875e+03,
                      le:7.1250563859939575e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:111., le:6.7619156837463379e-01 }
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
               splits:
                  - { var:63, quality:1477., le:1.5477439388632774e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.9071014404296875e+02,
                      le:2.8354186564683914e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:1.3023703002929688e+02,
                      le:9.7832965850830078e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:135., le:6.4883208274841309e-01 }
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
                  - { var:35, quality:1.5124248046875000e+03,
                      le:1.4917549490928650e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:647., le:2.3861107230186462e-01 }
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
                  - { var:7, quality:2.0411633300781250e+03,
                      le:9.2165756225585938e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.5831093750000000e+03,
                      le:8.9827585220336914e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.5598779296875000e+03,
                      le:8.6539089679718018e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:5.4250000000000000e+01,
                      le:3.6519587039947510e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8., le:6.4775332808494568e-02 }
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
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.5136719970703125e+03,
                      le:9.6671664714813232e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3., le:7.6278495788574219e-01 }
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
               splits:
                  - { var:13, quality:1.5140013427734375e+03,
                      le:8.6666667461395264e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.5132221679687500e+03,
                      le:5.1367390155792236e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:9., le:4.9916943907737732e-01 }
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
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:41., le:6.9881433248519897e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:5.6687127685546875e+02,
                      le:5.6549645960330963e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.8319525146484375e+02,
                      le:4.2210018634796143e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:1.5575259399414062e+02,
                      le:3.2915893942117691e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.0741886901855469e+02,
                      le:4.9218532443046570e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:5., le:3.8940584659576416e-01 }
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
               splits:
                  - { var:34, quality:1.0403636169433594e+02,
                      le:9.5602293731644750e-04 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.3222221374511719e+01,
                      le:1.0293061733245850e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:7.6666665077209473e+00,
                      le:2.9901960492134094e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3., le:6.0202777385711670e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:9.5466545104980469e+01,
                      le:2.6330196857452393e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.1800003051757812e+01,
                      le:9.1271007061004639e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:40., le:6.6529983282089233e-01 }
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
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:33., le:8.8320660591125488e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.3585937500000000e+02,
                      le:4.7681462764739990e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.7240234375000000e+02,
                      le:6.0553707182407379e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5.2803619384765625e+02,
                      le:5.9848189353942871e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:4.9104663085937500e+02,
                      le:1.9938675686717033e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:3.8004675292968750e+02,
                      le:9.6711801597848535e-04 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:382., le:4.9669605493545532e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:6., le:6.3432478904724121e-01 }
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
                  - { var:12, quality:122., le:7.9649305343627930e-01 }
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
               splits:
                  - { var:16, quality:57., le:8.0557119846343994e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.7339999389648438e+02,
                      le:8.9274185895919800e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:22., le:3.3464854955673218e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:18., le:2.9510018229484558e-01 }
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
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.9402581787109375e+03,
                      le:7.4716699123382568e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.8366558837890625e+02,
                      le:3.2451797276735306e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:431., le:7.1929603815078735e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.9203131103515625e+02,
                      le:5.5239856243133545e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:8, quality:3.4600897216796875e+02,
                      le:5.4183977842330933e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:3.5160000610351562e+02,
                      le:5.6679564714431763e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:8.5000000000000000e+00,
                      le:5.3871566057205200e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4., le:5.6522727012634277e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:13., le:3.1543627381324768e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:4., le:4.1983108967542648e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:169, quality:5.6944061279296875e+02,
                      le:3.4850349184125662e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:4.7462283325195312e+02,
                      le:8.2379862666130066e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.7143096923828125e+02,
                      le:7.2897017002105713e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:160, quality:3.0822714233398438e+02,
                      le:6.6050200257450342e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.1500640869140625e+02,
                      le:7.2771060466766357e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:312., le:1.0215463116765022e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.5614846801757812e+02,
                      le:6.6239178180694580e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.4654722595214844e+02,
                      le:1.0883871316909790e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.0864968872070312e+02,
                      le:1.0703704357147217e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.0558222198486328e+02,
                      le:1.2639552354812622e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:6.8910446166992188e+01,
                      le:2.1306192502379417e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:6.0135593414306641e+01,
                      le:6.4414680004119873e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:74., le:8.3298599720001221e-01 }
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
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:71., le:8.4578526020050049e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:177, quality:1.5444252929687500e+03,
                      le:1.8806161824613810e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:1.5515524902343750e+03,
                      le:1.8462007865309715e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.5534090576171875e+03,
                      le:1.4622020535171032e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1584., le:9.5614033937454224e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:13., le:1.3759487867355347e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.9330770263671875e+03,
                      le:7.7339005470275879e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.6387585449218750e+02,
                      le:6.4836621284484863e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:63, quality:4.9939672851562500e+02,
                      le:3.1543750083073974e-05 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:200, quality:3.9687310791015625e+02,
                      le:5.8823527069762349e-04 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3.2646075439453125e+02,
                      le:3.0246677994728088e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:1.5082028198242188e+02,
                      le:1.1352037079632282e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:1.3001174926757812e+02,
                      le:6.2484347820281982e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:6.1942455291748047e+01,
                      le:7.6614245772361755e-02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:17, quality:4.2888889312744141e+01,
                      le:3.8272496312856674e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:9., le:2.6288110762834549e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:4.8066665649414062e+01,
                      le:9.3186628818511963e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:166, quality:3.7555557250976562e+01,
                      le:3.0349013395607471e-03 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:2.9600000381469727e+01,
                      le:6.8395629525184631e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:6., le:2.3804116994142532e-02 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.4904762268066406e+01,
                      le:3.7643495202064514e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6., le:5.2117985486984253e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.2153845787048340e+01,
                      le:9.9761247634887695e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:13., le:6.4454597234725952e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:9.3823234558105469e+01,
                      le:9.9499213695526123e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4., le:8.5005700588226318e-01 }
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
               splits:
                  - { var:7, quality:99., le:8.5531008243560791e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.8700735473632812e+02,
                      le:1.3125000000000000e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:272., le:3.9761906862258911e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.6428314208984375e+02,
                      le:5.9079003334045410e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.1168383789062500e+02,
                      le:6.0609325766563416e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5.0954858398437500e+02,
                      le:6.1306488513946533e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:525., le:2.8458885848522186e-02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5362962341308594e+02,
                      le:5.1281370222568512e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:27., le:5.4577308893203735e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:1.1734210205078125e+02,
                      le:1.7381686484441161e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:132, quality:6.0032257080078125e+01,
                      le:1.0729613713920116e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:84, quality:4.6520000457763672e+01,
                      le:7.1360607398673892e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:46., le:4.9523812532424927e-01 }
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
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:128, quality:1.5402197265625000e+03,
                      le:1.1441647075116634e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.5620051269531250e+03,
                      le:2.9798918962478638e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1554., le:4.7988253831863403e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.3765946044921875e+03,
                      le:3.6949451896362007e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.9473999023437500e+03,
                      le:9.2980295419692993e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:49, quality:1.6402595214843750e+03,
                      le:4.3428568169474602e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:116, quality:1.6191929931640625e+03,
                      le:1.8791136145591736e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.7551987304687500e+03,
                      le:8.3409869670867920e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:49, quality:6.9256408691406250e+01,
                      le:8.8495574891567230e-04 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:78., le:4.5439589023590088e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1689., le:5.8012813329696655e-02 }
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
                  - { var:2, quality:7.1647558593750000e+02,
                      le:2.9082164168357849e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:389., le:1.3137254714965820e+00 }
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
               splits:
                  - { var:31, quality:5.9319726562500000e+02,
                      le:3.3769742585718632e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.4906384277343750e+02,
                      le:6.3953387737274170e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:9, quality:4.0333332061767578e+01,
                      le:8.4554064273834229e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:3.9333332061767578e+01,
                      le:6.4587187767028809e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6., le:8.3555477857589722e-01 }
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
               splits:
                  - { var:1, quality:1.7250000000000000e+01,
                      le:5.4308339953422546e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:8., le:2.2675506770610809e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.2373156738281250e+02,
                      le:6.0654703527688980e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:149., le:1.3842974603176117e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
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
                  - { var:33, quality:1.5329779052734375e+03,
                      le:5.6294143199920654e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:2.0550419921875000e+03,
                      le:9.2165756225585938e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.6655238037109375e+03,
                      le:3.5976417362689972e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:21., le:3.5686358809471130e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.0108850097656250e+02,
                      le:2.8514742851257324e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:3.7611386108398438e+02,
                      le:4.2035356163978577e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:3.7548513793945312e+02,
                      le:1.8248175038024783e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:303., le:1.3375350236892700e+00 }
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
               splits:
                  - { var:23, quality:5.9372253417968750e+02,
                      le:4.3798917904496193e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:5.5223071289062500e+02,
                      le:1.7929174005985260e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.7886729431152344e+02,
                      le:5.1980543881654739e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:229, quality:1.1470370483398438e+02,
                      le:6.4102566102519631e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:216., le:6.0609325766563416e-02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:9.4105262756347656e+01,
                      le:6.1032887548208237e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:19., le:5.6358024477958679e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:31, quality:482., le:2.4538291618227959e-03 }
            -
               depth: 2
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
                  - { var:15, quality:1.4410270996093750e+03,
                      le:6.6146379709243774e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8587725830078125e+03,
                      le:9.3617886304855347e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.7916042480468750e+03,
                      le:9.7592244856059551e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:183, quality:1.5986098632812500e+03,
                      le:7.0091776549816132e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.6170201416015625e+03,
                      le:4.8102393746376038e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.5831777343750000e+03,
                      le:8.6998653411865234e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.7801130676269531e+02,
                      le:8.6375761032104492e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.7508332824707031e+02,
                      le:7.0562863349914551e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:24., le:4.9115739762783051e-02 }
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
               value: 4.
               norm_class_idx: 4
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
               splits:
                  - { var:12, quality:197., le:9.0479779243469238e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:6.1767596435546875e+02,
                      le:3.2259693834930658e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.8003240966796875e+02,
                      le:9.0365588665008545e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:18, quality:1.8360627746582031e+02,
                      le:5.1807051897048950e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:7, quality:1.6476789855957031e+02,
                      le:1.2089285850524902e+00 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:4.9720932006835938e+01,
                      le:4.6093828976154327e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:35., le:4.8175963759422302e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:18., le:1.5948274731636047e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:1.6315383911132812e+02,
                      le:6.3868558406829834e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:13., le:2.1503053605556488e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:71, quality:6.4719299316406250e+01,
                      le:1.1395348608493805e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:5.3250000000000000e+01,
                      le:6.6523604094982147e-02 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:8., le:8.8567167520523071e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4.7002584838867188e+02,
                      le:2.1576929837465286e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:177, quality:2.0317822265625000e+02,
                      le:1.0330578079447150e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.9721015930175781e+02,
                      le:5.7100200653076172e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.9550000000000000e+02,
                      le:2.0066056400537491e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4., le:6.3769960403442383e-01 }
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
                  - { var:11, quality:3.0635571289062500e+02,
                      le:6.2654018402099609e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.8733438110351562e+02,
                      le:4.1948985308408737e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.4480830383300781e+02,
                      le:4.1075371205806732e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.3915383911132812e+02,
                      le:9.6046173572540283e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.1399999618530273e+01,
                      le:3.4981906414031982e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:5., le:6.9832400185987353e-04 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:10., le:8.5588467121124268e-01 }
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
                  - { var:19, quality:5.0592594146728516e+01,
                      le:1.3089777529239655e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:50., le:3.5779091715812683e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:8., le:3.7385812401771545e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:117, quality:9.4205131530761719e+01,
                      le:1.5350876748561859e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:1.0637593841552734e+02,
                      le:4.8599138855934143e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:9.6368423461914062e+01,
                      le:9.6777772903442383e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:9.7542854309082031e+01,
                      le:4.4198617339134216e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:9.1076385498046875e+01,
                      le:6.7267584800720215e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:8.7533332824707031e+01,
                      le:5.6635832786560059e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9., le:1.0507766008377075e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5633333206176758e+01,
                      le:7.5869286060333252e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:4., le:3.4567952156066895e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.3333333015441895e+01,
                      le:7.6891165971755981e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5., le:2.7352478355169296e-02 }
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
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.4673204345703125e+03,
                      le:3.5098816733807325e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.9657358398437500e+03,
                      le:7.4559617042541504e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:201, quality:5.8006793212890625e+02,
                      le:2.0424836839083582e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.7984097290039062e+02,
                      le:7.1995961666107178e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.2739465332031250e+02,
                      le:2.6183487847447395e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.1984802246093750e+02,
                      le:5.1270730793476105e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:164, quality:1.9504040527343750e+02,
                      le:5.1867221482098103e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:198., le:6.2727016210556030e-01 }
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
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:5.2451614379882812e+01,
                      le:7.0430114865303040e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.0500000000000000e+01,
                      le:9.0990257263183594e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.2909090042114258e+01,
                      le:1.0829260200262070e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:11., le:5.5139935016632080e-01 }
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
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.3781817626953125e+02,
                      le:5.1068656146526337e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:88., le:3.0781671404838562e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.4846002197265625e+02,
                      le:2.8573889285326004e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:1.6401219177246094e+02,
                      le:7.2765368223190308e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:133, quality:1.6219999694824219e+02,
                      le:2.2526448592543602e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:9., le:7.3937726020812988e-01 }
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
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:4.1229797363281250e+02,
                      le:1.0365335270762444e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.0650161743164062e+02,
                      le:8.2028400897979736e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:9.8288787841796875e+01,
                      le:8.8137888908386230e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:21., le:3.4330040216445923e-01 }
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
                  - { var:38, quality:8.7375000000000000e+01,
                      le:5.9767240285873413e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:4.4170211791992188e+01,
                      le:2.3819930851459503e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:47., le:6.7300504446029663e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.5833721923828125e+02,
                      le:7.5854197144508362e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.6142602539062500e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.7141754150390625e+02,
                      le:6.0835266113281250e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:4.5955865478515625e+02,
                      le:8.3194673061370850e-04 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:3.3915606689453125e+02,
                      le:9.9848544597625732e-01 }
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
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:22., le:9.9838149547576904e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:1.6018892822265625e+03,
                      le:5.9512313455343246e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.5965447998046875e+03,
                      le:7.7365744113922119e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:60., le:9.0714287757873535e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:1.5600051269531250e+03,
                      le:9.8398171365261078e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1563., le:8.3593750000000000e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:15., le:4.5300066471099854e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:22, quality:3.5317221069335938e+02,
                      le:1.6740082204341888e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:17, quality:3.5213333129882812e+02,
                      le:3.6198351532220840e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:1.3333333015441895e+01,
                      le:1.3199999928474426e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:180, quality:6., le:3.0674845911562443e-03 }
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
                  - { var:0, quality:1.7336148681640625e+03,
                      le:7.0601627230644226e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:5.3606115722656250e+02,
                      le:1.2999999523162842e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:134, quality:3.5300656127929688e+02,
                      le:1.8682728987187147e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:6.8790338134765625e+02,
                      le:2.8565976768732071e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:4.0348571777343750e+02,
                      le:4.2206114158034325e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.1207766723632812e+02,
                      le:2.5512088090181351e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.2688400268554688e+02,
                      le:1.4227642118930817e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:1.7822711181640625e+02,
                      le:2.5557931512594223e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:1.6086181640625000e+02,
                      le:4.8449612222611904e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.5855619812011719e+02,
                      le:5.1980543881654739e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:33, quality:1.0343523406982422e+02,
                      le:1.5338174998760223e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.1802439117431641e+02,
                      le:4.9955070018768311e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.0781286621093750e+02,
                      le:6.5540993213653564e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:38., le:4.2315006256103516e-02 }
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
               splits:
                  - { var:14, quality:8.5223304748535156e+01,
                      le:9.0448218584060669e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
                  - { var:52, quality:6.7157546997070312e+01,
                      le:4.5134484767913818e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:9., le:5.2360273897647858e-02 }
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
                  - { var:0, quality:67., le:6.1533011496067047e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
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
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:2.0037142333984375e+03,
                      le:1.0913500189781189e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:6.3697149658203125e+02,
                      le:2.1134334802627563e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:4.7720587158203125e+02,
                      le:7.2115397453308105e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:87, quality:4.7003814697265625e+02,
                      le:8.6214348673820496e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:472., le:6.8042084574699402e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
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
                  - { var:5, quality:1.8866773681640625e+03,
                      le:6.4084246754646301e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:217, quality:6.5016693115234375e+02,
                      le:2.0383203809615225e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.6436071777343750e+02,
                      le:4.9946751445531845e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.6475933837890625e+02,
                      le:9.2765200138092041e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4714367675781250e+02,
                      le:6.1874079704284668e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:114, quality:3.0153048706054688e+02,
                      le:7.1560014039278030e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:166, quality:2.8673229980468750e+02,
                      le:1.0615711798891425e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:2.8903106689453125e+02,
                      le:7.2337377071380615e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:3.0131924438476562e+02,
                      le:2.7914109826087952e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:164, quality:3.0410424804687500e+02,
                      le:1.0593220358714461e-03 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:3.0302621459960938e+02,
                      le:7.7094584703445435e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:305., le:1.5899123251438141e-01 }
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 12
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
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:3.9669168090820312e+02,
                      le:4.9894422292709351e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.6517221069335938e+02,
                      le:6.2700390815734863e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.5902499389648438e+02,
                      le:1.2413232028484344e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:80., le:8.3033072948455811e-01 }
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
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6223664855957031e+02,
                      le:5.1973223686218262e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.3218321228027344e+02,
                      le:3.4722322225570679e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:7.0186988830566406e+01,
                      le:1.5419446863234043e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:7.9483512878417969e+01,
                      le:1.5378779172897339e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:55., le:8.9995133876800537e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4.8335662841796875e+01,
                      le:9.5156633853912354e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.0428571701049805e+01,
                      le:1.2081280350685120e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.7941177368164062e+01,
                      le:1.3484485447406769e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:17., le:1.5085408091545105e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:33., le:2.5591570138931274e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.8795455932617188e+01,
                      le:9.1064417362213135e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:7.6784812927246094e+01,
                      le:4.9503880739212036e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:6.9641029357910156e+01,
                      le:2.1957803517580032e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.9583335876464844e+01,
                      le:9.2762881517410278e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.7636360168457031e+01,
                      le:8.8750827312469482e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:11., le:6.1554428189992905e-02 }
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
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.8634365234375000e+03,
                      le:8.3640014054253697e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1821., le:9.9933715537190437e-03 }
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8411022949218750e+03,
                      le:9.2980295419692993e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:50, quality:1.5782899169921875e+03,
                      le:5.8719906519399956e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6461085205078125e+03,
                      le:1.0401642322540283e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.6316760253906250e+03,
                      le:4.8142787814140320e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:1.6112725830078125e+03,
                      le:1.5105740167200565e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.6282353515625000e+03,
                      le:3.5976417362689972e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:17., le:4.9681529402732849e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:104., le:7.2496118955314159e-03 }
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
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.6736108398437500e+02,
                      le:6.1938488483428955e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:395., le:1.6936507225036621e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.6331286621093750e+02,
                      le:9.2263543605804443e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.8007919311523438e+02,
                      le:9.6968775987625122e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:3.1214996337890625e+02,
                      le:1.4475432038307190e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:3.2001898193359375e+02,
                      le:4.8333334922790527e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:66, quality:3.1201910400390625e+02,
                      le:8.7108014849945903e-04 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.1008691406250000e+02,
                      le:9.7968506813049316e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:25., le:1.5333333015441895e+00 }
            -
               depth: 9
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
               splits:
                  - { var:116, quality:2.8701419067382812e+02,
                      le:8.7412586435675621e-04 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:166, quality:141., le:3.8850039243698120e-02 }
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
               value: 2.
               norm_class_idx: 2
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:4.4809545898437500e+02,
                      le:1.4227642118930817e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.7068664550781250e+02,
                      le:-5.3260147571563721e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:2.0736210632324219e+02,
                      le:6.6050200257450342e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:190., le:6.3885889947414398e-02 }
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
               splits:
                  - { var:37, quality:25., le:6.9902199506759644e-01 }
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
                  - { var:114, quality:1.1338298034667969e+02,
                      le:8.7873463053256273e-04 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:4.3173912048339844e+01,
                      le:9.8425596952438354e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.3142856597900391e+01,
                      le:1.0954415798187256e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:7., le:5.3874886035919189e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.2461343383789062e+02,
                      le:1.2232719361782074e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.3935214233398438e+02,
                      le:9.5885419845581055e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:1.2801597595214844e+02,
                      le:6.0872685909271240e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.1112281036376953e+02,
                      le:3.2568043470382690e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:9.9153152465820312e+01,
                      le:5.0653702020645142e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:9.9660552978515625e+01,
                      le:7.3696583509445190e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:109., le:6.0662370175123215e-02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:43., le:5.6224662810564041e-02 }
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
                  - { var:52, quality:5.8533332824707031e+01,
                      le:1.8560830503702164e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5.6571430206298828e+01,
                      le:3.9735369384288788e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.1498394012451172e+02,
                      le:6.4210200309753418e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.0416513824462891e+02,
                      le:3.3374693244695663e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.0336734771728516e+02,
                      le:5.4569429159164429e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.4645454406738281e+01,
                      le:8.8718879222869873e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:44., le:2.6374822854995728e-01 }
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
               splits:
                  - { var:19, quality:5., le:1.2147942185401917e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.2568627357482910e+01,
                      le:9.5390582084655762e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:1.5285714149475098e+01,
                      le:1.2078519165515900e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7., le:5.0759620964527130e-02 }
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
                  - { var:10, quality:6., le:7.1195435523986816e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.5451365966796875e+03,
                      le:1.5069586038589478e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:217, quality:612., le:2.0383203809615225e-04 }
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
                  - { var:22, quality:1.2559735107421875e+03,
                      le:9.5850712060928345e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.3116756591796875e+03,
                      le:9.9835026264190674e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.0400775146484375e+03,
                      le:4.3175797909498215e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.5384320068359375e+02,
                      le:6.3068985939025879e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.5427154541015625e+02,
                      le:5.5026035755872726e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.5215618896484375e+02,
                      le:6.1385005712509155e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.5118182373046875e+02,
                      le:2.8988610953092575e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.6120689392089844e+01,
                      le:4.7249779105186462e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:29., le:9.0439273044466972e-03 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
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
               value: 4.
               norm_class_idx: 4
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.1287636718750000e+03,
                      le:1.0161290168762207e+00 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:984., le:6.9963797926902771e-02 }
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
                  - { var:10, quality:1.6432928466796875e+02,
                      le:7.0703446865081787e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.4515565490722656e+02,
                      le:3.4157207608222961e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:5.7295082092285156e+01,
                      le:7.8561609983444214e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:61., le:3.7580311298370361e-02 }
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
                  - { var:21, quality:1.0443373870849609e+02,
                      le:8.8123197201639414e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.0375000000000000e+02,
                      le:9.0680062770843506e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:9.7905059814453125e+01,
                      le:6.3519513607025146e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.6484127044677734e+01,
                      le:3.7761604785919189e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:36., le:4.5696012675762177e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:3.6527778625488281e+01,
                      le:5.6101691722869873e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:2.2500000000000000e+01,
                      le:5.5354523658752441e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
               splits:
                  - { var:38, quality:5.8709293365478516e+01,
                      le:5.2653849124908447e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:4.8040817260742188e+01,
                      le:8.8585329055786133e-01 }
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
               splits:
                  - { var:38, quality:1.9421052932739258e+01,
                      le:5.5134439468383789e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:19., le:7.2943902015686035e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.2321430206298828e+01,
                      le:9.9936223030090332e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.4037036895751953e+01,
                      le:6.0869848728179932e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:54., le:6.1452589929103851e-02 }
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
               value: 0.
               norm_class_idx: 0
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
                  - { var:2, quality:1.8125670166015625e+03,
                      le:4.9225434660911560e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:8.5264990234375000e+02,
                      le:6.2966489791870117e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.9769195556640625e+02,
                      le:3.7719070911407471e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:14, quality:1.8809474182128906e+02,
                      le:2.2584305703639984e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:24, quality:190., le:5.2640813589096069e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:6.1869464111328125e+02,
                      le:6.1134427785873413e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:5.6927941894531250e+02,
                      le:8.1814847886562347e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.8172619628906250e+02,
                      le:2.6162427663803101e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.4804443359375000e+02,
                      le:1.1133483052253723e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:45., le:4.9829059839248657e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.7106532287597656e+02,
                      le:4.7424799203872681e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8235853576660156e+02,
                      le:4.1338052600622177e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.5870393371582031e+02,
                      le:3.3223137259483337e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:3., le:9.1586577892303467e-01 }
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
               splits:
                  - { var:3, quality:1.5901249694824219e+02,
                      le:7.5940465927124023e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:160., le:1.9417476141825318e-03 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:2.8545454025268555e+01,
                      le:4.1961765289306641e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:2.7600000381469727e+01,
                      le:9.9931693077087402e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.6275861740112305e+01,
                      le:1.0161290168762207e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:26., le:1.0703704357147217e+00 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:44, quality:1.4538302001953125e+03,
                      le:2.6314404749427922e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.9771403808593750e+03,
                      le:9.3086481094360352e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.6180490722656250e+03,
                      le:3.6053991317749023e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:163., le:4.8142787814140320e-01 }
            -
               depth: 5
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
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:369., le:3.0585318803787231e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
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
                  - { var:113, quality:1.2298083496093750e+03,
                      le:1.4288724632933736e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.4893094482421875e+03,
                      le:2.4810768663883209e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:29, quality:1.3656656494140625e+03,
                      le:6.7921437323093414e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.3807153320312500e+03,
                      le:4.8010712862014771e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.2500059814453125e+03,
                      le:3.7776000797748566e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:112, quality:1.2522539062500000e+03,
                      le:8.2101806765422225e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:68, quality:1.2136031494140625e+03,
                      le:1.6499427147209644e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:55, quality:1.0864946289062500e+03,
                      le:8.4317033179104328e-04 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1.1797650146484375e+03,
                      le:1.7412684857845306e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.2009709472656250e+03,
                      le:9.4134354591369629e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.1651641845703125e+03,
                      le:9.8900175094604492e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:16., le:5.0106730312108994e-02 }
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.1609110107421875e+03,
                      le:9.5850014686584473e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.7785263061523438e+01,
                      le:8.1550860404968262e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:19., le:1.3878045976161957e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.9750000000000000e+01,
                      le:6.1514876782894135e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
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
               splits:
                  - { var:4, quality:1.8586956787109375e+02,
                      le:7.0413911342620850e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3.9375000000000000e+01,
                      le:1.8307125568389893e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.4385715484619141e+01,
                      le:1.0456349849700928e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:70, quality:20., le:2.7075812686234713e-03 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:28., le:5.8411580324172974e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3.7173904418945312e+02,
                      le:3.8501445669680834e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:70, quality:2.0554875183105469e+02,
                      le:3.3761292695999146e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:3.1077981567382812e+02,
                      le:5.4891109466552734e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:6.2932331085205078e+01,
                      le:9.9896478652954102e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:5.9705883026123047e+01,
                      le:1.8726591952145100e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:85., le:1.5018315613269806e-01 }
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
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.1720870971679688e+02,
                      le:4.1654340922832489e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:2.4746340942382812e+02,
                      le:1.5412186086177826e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.4425000000000000e+02,
                      le:6.0973718762397766e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:8., le:6.7118965089321136e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.2115652465820312e+02,
                      le:7.9999989271163940e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:48, quality:1.0915789794921875e+02,
                      le:6.5359479049220681e-04 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:86, quality:114., le:1.3180638849735260e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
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
               splits:
                  - { var:27, quality:3.6301031494140625e+02,
                      le:1.4314927160739899e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:3.7618948364257812e+02,
                      le:-4.1349202394485474e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:380., le:4.3647736310958862e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.4206166992187500e+03,
                      le:3.5345058422535658e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.3070550537109375e+03,
                      le:6.6850960254669189e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:6.3432067871093750e+02,
                      le:4.5212237164378166e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.9159039306640625e+02,
                      le:6.6184079647064209e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.0384844970703125e+02,
                      le:5.9981197118759155e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4.7235415649414062e+02,
                      le:9.1979020833969116e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.0320715332031250e+02,
                      le:7.5888693332672119e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:2.5527067565917969e+02,
                      le:9.6995866298675537e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.6203137207031250e+02,
                      le:3.5166904330253601e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:2.5110389709472656e+02,
                      le:8.8844442367553711e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:77., le:1.0062070563435555e-02 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.9809524536132812e+02,
                      le:6.3272774219512939e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:21., le:7.9444444179534912e-01 }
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
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:138., le:9.6237182617187500e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:4.1591354370117188e+02,
                      le:6.5684795379638672e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.9255244445800781e+02,
                      le:6.8425929546356201e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.7563514709472656e+02,
                      le:9.5885419845581055e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.7561143493652344e+02,
                      le:1.2959000468254089e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:9.7754714965820312e+01,
                      le:1.7929174005985260e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:7.7075500488281250e+01,
                      le:6.0103321075439453e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.6243904113769531e+01,
                      le:4.6929523348808289e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:3.0444999694824219e+01,
                      le:4.1550642251968384e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:33, quality:52., le:1.6721361316740513e-03 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.0901834869384766e+02,
                      le:4.2747303843498230e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.0704650878906250e+02,
                      le:6.4112555980682373e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:43., le:9.9704718589782715e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.6921569824218750e+01,
                      le:7.3687267303466797e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.5382980346679688e+01,
                      le:7.6879394054412842e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.1848484039306641e+01,
                      le:7.6689040660858154e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:4.0571430206298828e+01,
                      le:1.3905113935470581e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:14., le:1.4227479696273804e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:3., le:5.4241340607404709e-02 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.7054054260253906e+01,
                      le:3.5186970233917236e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:36., le:9.3996417522430420e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:2.4021723937988281e+02,
                      le:6.9245941936969757e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:2.3636000061035156e+02,
                      le:-5.8657336235046387e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:7., le:7.4551922082901001e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.0171897583007812e+03,
                      le:7.9693746566772461e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:56, quality:9.4493792724609375e+02,
                      le:5.8846606407314539e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.1263311767578125e+03,
                      le:5.7734467089176178e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.3032463073730469e+02,
                      le:6.7683672904968262e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:1.1012612915039062e+02,
                      le:2.7914109826087952e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:1.0901834869384766e+02,
                      le:1.8360996246337891e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:201, quality:109., le:1.2003929167985916e-01 }
            -
               depth: 9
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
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
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:185, quality:171., le:2.6433509774506092e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:49., le:8.4524881839752197e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:3, quality:3.6655493164062500e+02,
                      le:9.1043102741241455e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:363., le:5.2978238090872765e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:13., le:5.3406931459903717e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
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
                  - { var:4, quality:1.9787287597656250e+03,
                      le:7.4716699123382568e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:7.3093560791015625e+02,
                      le:2.3809522390365601e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.2297613525390625e+02,
                      le:6.3100290298461914e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:5.9081018066406250e+02,
                      le:6.6380724310874939e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.9993704223632812e+02,
                      le:-9.1762393712997437e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.4550469970703125e+02,
                      le:6.1725115776062012e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:40., le:1.9756838679313660e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.2502438354492188e+02,
                      le:1.3583345711231232e-01 }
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
                  - { var:19, quality:2.5412440490722656e+02,
                      le:6.6373050212860107e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:2.4661721801757812e+02,
                      le:6.0835266113281250e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.8923994445800781e+02,
                      le:6.4408105611801147e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:2.1835748672485352e+01,
                      le:9.5680761337280273e-01 }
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
                  - { var:4, quality:1.8518815612792969e+02,
                      le:7.1987324953079224e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.5553334045410156e+02,
                      le:6.0662370175123215e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:5.8035087585449219e+01,
                      le:9.1306990385055542e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:57., le:7.9153203964233398e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:33., le:5.5549666285514832e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:358., le:6.3512869179248810e-02 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:3.8202145385742188e+02,
                      le:4.3647736310958862e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:373., le:2.3403544910252094e-03 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.6051156005859375e+03,
                      le:-6.6760605573654175e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.6039090576171875e+03,
                      le:9.4051533937454224e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:39, quality:9.3999996185302734e+00,
                      le:3.7925126962363720e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5., le:5.6881535053253174e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.4592239990234375e+03,
                      le:1.1660447489703074e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2.0167423095703125e+03,
                      le:4.9997307360172272e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.3295489501953125e+02,
                      le:2.8492568060755730e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:3.8541558837890625e+02,
                      le:1.3949842751026154e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0600665283203125e+02,
                      le:5.1367405802011490e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:301., le:2.2110957652330399e-02 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.6529986572265625e+02,
                      le:1.6130952835083008e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.3327008056640625e+02,
                      le:9.9839556217193604e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.4905532836914062e+02,
                      le:5.2022617310285568e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.4753213500976562e+02,
                      le:5.7397812604904175e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:4., le:3.3365669846534729e-01 }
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
                  - { var:62, quality:2.4528572082519531e+02,
                      le:6.9735007127746940e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:2.4666666030883789e+01,
                      le:9.9656033515930176e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:9.3333330154418945e+00,
                      le:2.7851261198520660e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6., le:4.8033170402050018e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.8652902221679688e+02,
                      le:6.0826689004898071e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:155., le:7.0601627230644226e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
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
               splits:
                  - { var:0, quality:1.7041462402343750e+03,
                      le:1.5299940109252930e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.6430109863281250e+03,
                      le:1.4308611862361431e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1647., le:9.8957324028015137e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:13, quality:67., le:4.9736866354942322e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:4., le:1.2124515324831009e-01 }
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
                  - { var:7, quality:1.8429907226562500e+03,
                      le:9.2980295419692993e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.7088743896484375e+03,
                      le:1.7114795744419098e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6305589599609375e+03,
                      le:7.5158345699310303e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:18, quality:66., le:4.8308771848678589e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.6096229248046875e+03,
                      le:8.3072912693023682e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.6060198974609375e+03,
                      le:4.3158939480781555e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.6040758056640625e+03,
                      le:7.3045897483825684e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:422., le:9.6401321887969971e-01 }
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
                  - { var:117, quality:1.4142857551574707e+01,
                      le:2.3312883079051971e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:7., le:9.2289373278617859e-02 }
            -
               depth: 6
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:1.9857142639160156e+02,
                      le:3.3520135283470154e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:28., le:4.2747318744659424e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:6.3675659179687500e+02,
                      le:6.4052077941596508e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:184, quality:5.8084063720703125e+02,
                      le:2.1660650148987770e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.4063592529296875e+02,
                      le:9.1157698631286621e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.1740838623046875e+02,
                      le:5.3152531385421753e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.0004711914062500e+02,
                      le:7.3780345916748047e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:70, quality:5.0182006835937500e+02,
                      le:1.1203319579362869e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.9772375488281250e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:4.7394235229492188e+02,
                      le:4.9772730469703674e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.7425286865234375e+02,
                      le:4.8559790849685669e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.7249249267578125e+02,
                      le:9.6209287643432617e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:4.2114678955078125e+02,
                      le:3.6537349224090576e-02 }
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
               splits:
                  - { var:183, quality:5.2767440795898438e+01,
                      le:3.1578948255628347e-03 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:7., le:5.0639659166336060e-03 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:112, quality:3.6887042999267578e+01,
                      le:2.2372002713382244e-03 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:2.5514286041259766e+01,
                      le:4.8796182870864868e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:2.1799999237060547e+01,
                      le:2.5888225436210632e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.2800000190734863e+01,
                      le:6.4144408702850342e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:15., le:3.9393162727355957e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:28., le:4.8709295690059662e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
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
                  - { var:37, quality:6.0444442749023438e+01,
                      le:9.6812337636947632e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:3.9222221374511719e+01,
                      le:3.4971925616264343e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:6.5999999046325684e+00,
                      le:7.4082136154174805e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5., le:9.6003174781799316e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.2891322326660156e+02,
                      le:6.6111111640930176e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:31, quality:8.8557693481445312e+01,
                      le:6.4102566102519631e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:8.9242721557617188e+01,
                      le:3.3088326454162598e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:9.0386665344238281e+01,
                      le:9.9833166599273682e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3., le:5.1654064655303955e-01 }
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
               splits:
                  - { var:1, quality:100., le:4.6916063874959946e-02 }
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
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.4980392456054688e+01,
                      le:5.5812460184097290e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:51., le:5.7612303644418716e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:3.1771084594726562e+02,
                      le:1.5489749610424042e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:3.1566665649414062e+02,
                      le:3.2467532437294722e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:3., le:5.0257289409637451e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:9.3333330154418945e+00,
                      le:4.7830414026975632e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6., le:1.0436159372329712e+00 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.5247924804687500e+03,
                      le:5.2926681935787201e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.4997283935546875e+03,
                      le:3.3932137303054333e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.4941771240234375e+03,
                      le:4.8733884096145630e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7570880126953125e+03,
                      le:7.4716699123382568e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.9886318969726562e+02,
                      le:4.8710647970438004e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:1.0504166412353516e+02,
                      le:2.7452440932393074e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:48., le:8.9433813095092773e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.0777206420898438e+02,
                      le:6.1272948980331421e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:256., le:1.0995850712060928e-01 }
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
               splits:
                  - { var:183, quality:6.0367347717285156e+01,
                      le:8.2738943397998810e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:98., le:7.0390239357948303e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1603., le:6.5562546253204346e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.6372631835937500e+02,
                      le:6.1034691333770752e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:1.1172826385498047e+02,
                      le:1.5348710585385561e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.1590590667724609e+02,
                      le:2.7414817363023758e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5.5299999237060547e+01,
                      le:3.2026714086532593e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.8034481048583984e+01,
                      le:7.5798964500427246e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:57., le:6.1412036418914795e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.9768699645996094e+01,
                      le:6.2667620182037354e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:8.4043479919433594e+01,
                      le:1.2372526526451111e-01 }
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
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:137, quality:3.8023645019531250e+02,
                      le:4.0502226329408586e-04 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:2.7812179565429688e+02,
                      le:2.4015910457819700e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:114, quality:1.1027586364746094e+02,
                      le:8.5050195455551147e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:1.0921980285644531e+02,
                      le:2.0185708126518875e-04 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:9.9111114501953125e+01,
                      le:7.1745014190673828e-01 }
            -
               depth: 7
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
                  - { var:1, quality:15., le:6.1436273157596588e-02 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:2.0996527099609375e+02,
                      le:5.4809880256652832e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:2.8601074218750000e+02,
                      le:8.1699371337890625e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:186., le:9.2508278787136078e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:32, quality:493., le:3.1166318058967590e-01 }
            -
               depth: 2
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
                  - { var:10, quality:1.3026728515625000e+03,
                      le:7.2928923368453979e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:46, quality:5.9336993408203125e+02,
                      le:3.6949451896362007e-05 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8.2482403564453125e+02,
                      le:5.7953886687755585e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:5.8391387939453125e+02,
                      le:3.4416210651397705e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.4621972656250000e+02,
                      le:7.9833441972732544e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.0892987060546875e+02,
                      le:6.0616992413997650e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.3188391113281250e+02,
                      le:9.1746604442596436e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:5.3518664550781250e+02,
                      le:4.6296296641230583e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:525., le:4.7904193401336670e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:4.5044445037841797e+01,
                      le:1.8884867429733276e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:4.3133335113525391e+01,
                      le:1.1473135650157928e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:15., le:9.1717243194580078e-01 }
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
               splits:
                  - { var:53, quality:148., le:1.4433701336383820e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:29, quality:49., le:1.1670663952827454e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:304., le:8.0527579784393311e-01 }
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
                  - { var:65, quality:5.5601715087890625e+02,
                      le:2.6839240454137325e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:466., le:6.0741353034973145e-01 }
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
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.1421209716796875e+03,
                      le:8.2734346389770508e-02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:3, quality:1.9387850952148438e+02,
                      le:4.8425716161727905e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:5.9880001068115234e+01,
                      le:4.3728747405111790e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:6.7523811340332031e+01,
                      le:3.4527853131294250e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:6.3629943847656250e+01,
                      le:9.4653701782226562e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:4.7826667785644531e+01,
                      le:9.7582023590803146e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:50., le:6.8891882896423340e-01 }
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
                  - { var:19, quality:3., le:9.4888359308242798e-02 }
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
                  - { var:9, quality:31., le:9.1759258508682251e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.3051096191406250e+03,
                      le:5.8383931900607422e-05 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.1580429687500000e+03,
                      le:8.6702597141265869e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.1630017089843750e+03,
                      le:5.6599581241607666e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1161., le:6.7865006625652313e-02 }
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
               value: 5.
               norm_class_idx: 5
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
                  - { var:7, quality:1.8523485107421875e+03,
                      le:9.2980295419692993e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.8557214355468750e+03,
                      le:1.3886100053787231e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.6704393310546875e+03,
                      le:6.3678473234176636e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:21., le:4.4168764352798462e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1664., le:1.4727540838066489e-04 }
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
                  - { var:61, quality:228., le:5.4897428490221500e-03 }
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
                  - { var:15, quality:7.5344714355468750e+02,
                      le:6.2983345985412598e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:5.4978021240234375e+02,
                      le:4.2068112641572952e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:6.3256268310546875e+02,
                      le:6.5980344079434872e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:4.9458401489257812e+02,
                      le:9.0699607133865356e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:4.8185940551757812e+02,
                      le:1.3241524994373322e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.3033221435546875e+02,
                      le:-1.9561520218849182e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:169., le:5.1681458950042725e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.2856326293945312e+02,
                      le:3.4111028909683228e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:6.4113182067871094e+01,
                      le:2.4421833455562592e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:43., le:4.7059059143066406e-02 }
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
                  - { var:6, quality:1.7638494873046875e+02,
                      le:7.0494610071182251e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:9., le:3.3054393529891968e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.5004907226562500e+02,
                      le:6.1176668852567673e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:203., le:3.3624273538589478e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:51., le:4.5962366461753845e-01 }
            -
               depth: 11
               value: 3.
               norm_class_idx: 3
            -
               depth: 11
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
                  - { var:15, quality:33., le:-3.3747264742851257e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:2.1001156616210938e+02,
                      le:1.4394788444042206e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:201, quality:173., le:2.0251113164704293e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:389., le:3.5534583032131195e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.7654019775390625e+03,
                      le:9.2165756225585938e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.8088099365234375e+03,
                      le:2.0978937391191721e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.5664344482421875e+03,
                      le:8.0145239830017090e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.5742158203125000e+03,
                      le:5.6036871671676636e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:49, quality:1.5675146484375000e+03,
                      le:4.3252436444163322e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.5646162109375000e+03,
                      le:8.8343685865402222e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:127., le:3.7100788205862045e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:1.4491884765625000e+03,
                      le:8.7032020092010498e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:181, quality:3.7094973754882812e+02,
                      le:4.8419708013534546e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:3.5615197753906250e+02,
                      le:6.1820995807647705e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:55., le:8.0008661746978760e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:307., le:2.4455595761537552e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:20., le:5.9789385646581650e-02 }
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
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:68, quality:6., le:7.0472160587087274e-04 }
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
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:5.2505938720703125e+02,
                      le:1.3676138222217560e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:152, quality:4.6049801635742188e+02,
                      le:7.8771170228719711e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.6164440917968750e+02,
                      le:6.0609325766563416e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.0043151855468750e+02,
                      le:4.8631753772497177e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:1.2923529052734375e+02,
                      le:8.0432778596878052e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:1.2888888549804688e+02,
                      le:8.8477718830108643e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:85, quality:36., le:2.6094889640808105e-01 }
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
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:4.7900418090820312e+02,
                      le:3.9940746501088142e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:4.7601361083984375e+02,
                      le:4.8350617289543152e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.4504347229003906e+02,
                      le:1.3499212265014648e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:54, quality:3.0942398071289062e+02,
                      le:1.3598325848579407e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:2.2432557678222656e+02,
                      le:6.1652914155274630e-04 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:5, quality:4.1666667938232422e+01,
                      le:5.7967215776443481e-02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:3., le:9.5704132318496704e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.5811320495605469e+02,
                      le:8.7431013584136963e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:159., le:5.7828140258789062e-01 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.5522622680664062e+02,
                      le:8.9702248573303223e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:107., le:8.1771183013916016e-01 }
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
                  - { var:16, quality:267., le:7.8765034675598145e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.4647573242187500e+03,
                      le:6.6158449649810791e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.8074902343750000e+03,
                      le:6.0624267905950546e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:5.9493530273437500e+02,
                      le:2.0508026704192162e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:618., le:6.4655174501240253e-03 }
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
                  - { var:4, quality:1.8633388671875000e+03,
                      le:7.1791917085647583e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:5.5777374267578125e+02,
                      le:3.0268347263336182e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:14, quality:2.9003704833984375e+02,
                      le:8.8168621063232422e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:1, quality:216., le:5.8052714914083481e-02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:424., le:8.4476083517074585e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6000798339843750e+03,
                      le:6.1497688293457031e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5879013671875000e+03,
                      le:9.5790170133113861e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:142., le:5.9757429361343384e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.4746036376953125e+03,
                      le:8.7601804733276367e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:4.9989331054687500e+02,
                      le:2.2550225257873535e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.2256274414062500e+02,
                      le:5.5036652088165283e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:10, quality:2.5393930053710938e+02,
                      le:2.3882274329662323e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:181, quality:2.6630343627929688e+02,
                      le:1.0496453940868378e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:2.8711999511718750e+02,
                      le:5.7105306535959244e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:1.8333333969116211e+01,
                      le:5.0209205597639084e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:1.4500000000000000e+01,
                      le:2.7566370368003845e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:16., le:1.4440433122217655e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:11., le:6.8253889679908752e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.1415258789062500e+02,
                      le:7.4056267738342285e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:3.3097052001953125e+02,
                      le:6.8076960742473602e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.5514508056640625e+02,
                      le:7.6238024234771729e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:2.7503106689453125e+02,
                      le:1.0330578079447150e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.4766500854492188e+02,
                      le:6.2521135807037354e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:67, quality:2.9263158798217773e+01,
                      le:1.2118274025851861e-04 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.2903224945068359e+01,
                      le:5.7462239265441895e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:70, quality:1.9083333969116211e+01,
                      le:2.0351260900497437e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.8133333206176758e+01,
                      le:7.0506381988525391e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.4700527954101562e+02,
                      le:6.2428319454193115e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:29., le:1.0892988741397858e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:8., le:5.9841901063919067e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.3337557983398438e+02,
                      le:8.8506346940994263e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:1.3874011230468750e+02,
                      le:1.9780568778514862e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5469293212890625e+02,
                      le:4.0966309607028961e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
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
               splits:
                  - { var:16, quality:30., le:8.9092212915420532e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:112., le:3.3431515097618103e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.7654310607910156e+02,
                      le:8.3765208721160889e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:39, quality:75., le:2.4052841588854790e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.4050000000000000e+02,
                      le:4.8764392733573914e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4., le:6.5923750400543213e-01 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7518940429687500e+03,
                      le:7.9106444120407104e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:3.4078833007812500e+02,
                      le:7.2307690978050232e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.8793081665039062e+02,
                      le:4.8469405621290207e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:97., le:9.3375802040100098e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:1.6281929016113281e+02,
                      le:5.2748178859474137e-05 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.2042908477783203e+02,
                      le:6.4430281519889832e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:118., le:2.9675912111997604e-02 }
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
                  - { var:65, quality:19., le:1.2436775863170624e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:74., le:4.0875528939068317e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:62, quality:2.4267015075683594e+02,
                      le:8.2101806765422225e-04 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:67, quality:1505., le:1.3865100918337703e-03 }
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
                  - { var:28, quality:1.2230760498046875e+03,
                      le:9.6025967597961426e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.7225474853515625e+03,
                      le:5.8588542044162750e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.4930169677734375e+02,
                      le:8.4497123956680298e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:30, quality:172., le:3.7816844880580902e-02 }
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
                  - { var:5, quality:7.2580371093750000e+02,
                      le:2.8988610953092575e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:4.1801989746093750e+02,
                      le:3.2567922025918961e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.9828570556640625e+02,
                      le:7.8401362895965576e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:28., le:2.3981614038348198e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:3.4711151123046875e+02,
                      le:5.2582645416259766e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.8967132568359375e+02,
                      le:4.9491915106773376e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.0804159545898438e+02,
                      le:8.2774168252944946e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.7939999389648438e+02,
                      le:8.3104228973388672e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5., le:2.7878394722938538e-01 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.4122317504882812e+02,
                      le:6.3141572475433350e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.5800003051757812e+01,
                      le:5.6779123842716217e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:8.2500000000000000e+00,
                      le:1.1807401180267334e+00 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:6.5000000000000000e+00,
                      le:5.1937055587768555e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:4., le:1.3744530081748962e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.1171562194824219e+02,
                      le:7.0345616340637207e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:8.7989898681640625e+01,
                      le:5.2782613039016724e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:181, quality:8.7734695434570312e+01,
                      le:1.9684210419654846e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:9.6285713195800781e+01,
                      le:6.7398464679718018e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.5000000000000000e+00,
                      le:3.9192688465118408e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3.2242424011230469e+01,
                      le:9.3395628035068512e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.5437233886718750e+03,
                      le:5.3022146224975586e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.5414512939453125e+03,
                      le:6.4725291728973389e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:3.7656246948242188e+02,
                      le:8.6044847965240479e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:8, quality:2.2908531188964844e+02,
                      le:5.5965912342071533e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:49, quality:206., le:3.7548812542809173e-05 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:37, quality:18., le:6.3153409957885742e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:201., le:8.1996589899063110e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.3257019042968750e+03,
                      le:2.4657040834426880e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:1.2991732177734375e+03,
                      le:5.8205336332321167e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:9.1731036376953125e+02,
                      le:7.7622890472412109e-01 }
            -
               depth: 7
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:38., le:4.0700337849557400e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:19, quality:2.2403092956542969e+02,
                      le:1.4333771169185638e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:194., le:5.4897428490221500e-03 }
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
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:221., le:4.4025421142578125e-02 }
            -
               depth: 2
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
                  - { var:1, quality:1.8191323242187500e+03,
                      le:5.8052714914083481e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:26, quality:6.0160174560546875e+02,
                      le:1.9516002794262022e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.6977990722656250e+02,
                      le:4.8817284405231476e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3.3104217529296875e+02,
                      le:2.1089190244674683e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.0944247436523438e+02,
                      le:9.3375802040100098e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:1.0528571319580078e+02,
                      le:8.0432778596878052e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:112., le:3.5779170691967010e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:234., le:4.1676044464111328e-02 }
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
                  - { var:54, quality:5.2728417968750000e+02,
                      le:6.1105996370315552e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:4.7807061767578125e+02,
                      le:1.8592436611652374e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.0516812133789062e+02,
                      le:6.0624267905950546e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.1202133178710938e+02,
                      le:-5.0565195083618164e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.7126666259765625e+02,
                      le:8.9868509769439697e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:30., le:1.9379844889044762e-03 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.1819512176513672e+02,
                      le:8.8560229539871216e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:20, quality:41., le:1.6936065629124641e-02 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:64, quality:1.4424973144531250e+03,
                      le:4.6668257564306259e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.9960688476562500e+03,
                      le:8.6543738842010498e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1684., le:2.9775876551866531e-02 }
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.5567406005859375e+03,
                      le:5.6303966790437698e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:2.1289028320312500e+03,
                      le:5.6748487055301666e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:5.6785424804687500e+02,
                      le:6.6380724310874939e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.2258715820312500e+02,
                      le:9.0839958190917969e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:4.6340374755859375e+02,
                      le:4.7473683953285217e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:3.2064404296875000e+02,
                      le:3.3916309475898743e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.5229849243164062e+02,
                      le:1.9417476141825318e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:8.6094116210937500e+01,
                      le:9.3699294328689575e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:85., le:2.3629551753401756e-02 }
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
                  - { var:0, quality:8., le:4.7113165259361267e-02 }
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
                  - { var:2, quality:2.9770034790039062e+02,
                      le:4.1075371205806732e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.8122694396972656e+02,
                      le:9.9847245216369629e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:141., le:6.0966052114963531e-02 }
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
               splits:
                  - { var:17, quality:1.2643885040283203e+02,
                      le:3.1946483999490738e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:1.2085784149169922e+02,
                      le:1.5380759723484516e-03 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:136., le:6.0032837092876434e-02 }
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
               splits:
                  - { var:16, quality:3., le:8.8859963417053223e-01 }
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
               splits:
                  - { var:7, quality:2.9033334350585938e+02,
                      le:1.0846560001373291e+00 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:4.5384616851806641e+01,
                      le:1.0178570747375488e+00 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:39., le:3.3840648829936981e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:15., le:7.1672357618808746e-02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:31, quality:1718., le:5.8287288993597031e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:4.8703030395507812e+02,
                      le:7.6004631817340851e-02 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:66., le:2.6615813374519348e-01 }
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.3571691894531250e+03,
                      le:3.1543750083073974e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.2412489013671875e+03,
                      le:1.7381686484441161e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.3494858398437500e+03,
                      le:8.2977473735809326e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:2.0645363769531250e+03,
                      le:9.2980295419692993e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1.6520195312500000e+03,
                      le:8.9010283350944519e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:1642., le:3.2176740467548370e-02 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.5972698974609375e+02,
                      le:1.1043556928634644e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4.8056793212890625e+02,
                      le:1.8680274952203035e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.6825000000000000e+02,
                      le:3.0760558322072029e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:72., le:6.3354134559631348e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.8050000000000000e+02,
                      le:1.0960061550140381e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4.3304211425781250e+02,
                      le:2.5222189724445343e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.1427890777587891e+02,
                      le:6.2887728214263916e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:4.9943397521972656e+01,
                      le:6.1561024188995361e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:4.7352939605712891e+01,
                      le:7.0752954483032227e-01 }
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
               splits:
                  - { var:85, quality:7.5102561950683594e+01,
                      le:3.0491328239440918e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:75., le:4.7476187348365784e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:8., le:5.1717936992645264e-02 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:3.6377618408203125e+02,
                      le:5.2458930015563965e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:3.6335308837890625e+02,
                      le:6.8681320408359170e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:69, quality:3.5767822265625000e+02,
                      le:3.1274280045181513e-03 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.5851089477539062e+02,
                      le:9.9847066402435303e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:1.0076923370361328e+01,
                      le:2.3587051779031754e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:1.1181818008422852e+01,
                      le:3.5904848575592041e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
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
               splits:
                  - { var:16, quality:2.7934753417968750e+02,
                      le:8.1748163700103760e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:2.6278836059570312e+02,
                      le:8.2101806765422225e-04 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:1.6644146728515625e+02,
                      le:4.9555558711290359e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.7125000000000000e+02,
                      le:9.4831323623657227e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:8., le:5.2677369117736816e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.1166666984558105e+01,
                      le:5.9053808450698853e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.0199999809265137e+01,
                      le:1.1243588924407959e+00 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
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
                  - { var:62, quality:1.4531738281250000e+03,
                      le:3.6234499420970678e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:2.0111174316406250e+03,
                      le:5.8055296540260315e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:6.1584490966796875e+02,
                      le:2.2550225257873535e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.0867456054687500e+02,
                      le:9.2322432994842529e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.7431671142578125e+02,
                      le:4.0651339292526245e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:49, quality:78., le:2.1834061481058598e-03 }
            -
               depth: 6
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
               splits:
                  - { var:2, quality:3.2416683959960938e+02,
                      le:3.0187331140041351e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:3.1352893066406250e+02,
                      le:3.3016246743500233e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:2.3607594299316406e+02,
                      le:9.6739226579666138e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:237., le:1.5803921222686768e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:18., le:1.0900537967681885e+00 }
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
                  - { var:0, quality:5.5285327148437500e+02,
                      le:6.0609325766563416e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:518., le:6.4950084686279297e-01 }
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
                  - { var:61, quality:1765., le:3.2671164721250534e-02 }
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
                  - { var:33, quality:3.6228570556640625e+02,
                      le:3.3149946480989456e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:7., le:1.4314927160739899e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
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
                  - { var:16, quality:1.5415965576171875e+03,
                      le:6.5644049644470215e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:29, quality:598., le:6.6380724310874939e-02 }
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
                  - { var:27, quality:1.2943725585937500e+03,
                      le:4.2149879038333893e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:133, quality:9.7094598388671875e+02,
                      le:1.2432660441845655e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.1117817382812500e+03,
                      le:7.7187633514404297e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.9151202392578125e+02,
                      le:4.7448553144931793e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:4.1049847412109375e+02,
                      le:4.7991541028022766e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:2.8664459228515625e+02,
                      le:3.1746032182127237e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.9135308837890625e+02,
                      le:6.2756597995758057e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.9031018066406250e+02,
                      le:5.2601194381713867e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.9593537902832031e+02,
                      le:9.1947034001350403e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.2665985107421875e+02,
                      le:5.0729662179946899e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.1913722991943359e+02,
                      le:5.1982112228870392e-02 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.0868167877197266e+02,
                      le:2.3838000372052193e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:4.7586208343505859e+01,
                      le:3.2996162772178650e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.7310527801513672e+01,
                      le:3.9482891559600830e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:7.5719100952148438e+01,
                      le:6.2925410270690918e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.0285714149475098e+01,
                      le:6.8708634376525879e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:7.6553222656250000e+01,
                      le:8.2693791389465332e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:9.0598114013671875e+02,
                      le:4.9797430634498596e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:6.3788234710693359e+01,
                      le:8.4459461504593492e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:5.4648647308349609e+01,
                      le:1.8207283318042755e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:4.9162792205810547e+01,
                      le:1.3900862634181976e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3.1774192810058594e+01,
                      le:5.7471264153718948e-03 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:2.3333333969116211e+01,
                      le:6.4552053809165955e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6340908813476562e+02,
                      le:4.4594414532184601e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:1.7405128479003906e+02,
                      le:9.7276389598846436e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:39., le:2.3944847285747528e-02 }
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
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:4.3166665649414062e+02,
                      le:9.4199264049530029e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:181, quality:3., le:1.9684210419654846e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.4602326660156250e+03,
                      le:3.1549723644275218e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:185, quality:1.3451674804687500e+03,
                      le:2.6433509774506092e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.3389331054687500e+03,
                      le:3.7189137190580368e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.9901159667968750e+03,
                      le:4.7448553144931793e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.7541278076171875e+02,
                      le:8.7910211086273193e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0337609863281250e+02,
                      le:5.1591400057077408e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:133, quality:2.9410632324218750e+02,
                      le:1.5815418213605881e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:2.9505999755859375e+02,
                      le:7.2337377071380615e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.9419149780273438e+02,
                      le:5.9553575515747070e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:8.9125000000000000e+01,
                      le:6.5708816051483154e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:16., le:6.0096138715744019e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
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
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:133, quality:1.7133333206176758e+01,
                      le:1.2919896980747581e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.3500000000000000e+01,
                      le:8.7732917070388794e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:4., le:9.3827933073043823e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.3562524414062500e+02,
                      le:3.5022430121898651e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.9779858398437500e+02,
                      le:4.4604256749153137e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5537612915039062e+02,
                      le:9.5513653755187988e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.2532267761230469e+02,
                      le:6.0951209068298340e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:8.6226760864257812e+01,
                      le:6.7305850982666016e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.9671642303466797e+01,
                      le:6.6801077127456665e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:67., le:5.5550777912139893e-01 }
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
               splits:
                  - { var:2, quality:47., le:4.1830517351627350e-02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:5.2044776916503906e+01,
                      le:1.6207970678806305e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:5.6200000762939453e+01,
                      le:3.2131616026163101e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:5.4315788269042969e+01,
                      le:-3.3230134844779968e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:57., le:8.5093379020690918e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.6928000488281250e+03,
                      le:1.6469851136207581e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:38, quality:40., le:3.5467293858528137e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:202., le:3.3949267119169235e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:362., le:6.3051283359527588e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:5.6666665077209473e+00,
                      le:1.9735006988048553e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3., le:2.4028268456459045e-01 }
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
                  - { var:31, quality:1.2045843505859375e+03,
                      le:4.9408106133341789e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8169780273437500e+03,
                      le:4.7504134476184845e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:8.0731756591796875e+02,
                      le:8.9824700355529785e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5.6177539062500000e+02,
                      le:6.3083887100219727e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.5845245361328125e+02,
                      le:4.1476413607597351e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:5.6378948974609375e+02,
                      le:9.0851336717605591e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:5.6195361328125000e+02,
                      le:4.4247787445783615e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.6238940429687500e+02,
                      le:5.6561505794525146e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:557., le:6.1280615627765656e-02 }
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
                  - { var:20, quality:3.3551349639892578e+01,
                      le:9.9846410751342773e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:37., le:5.4676309227943420e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:10., le:5.6587207317352295e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:4., le:2.1592919528484344e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.2101709747314453e+02,
                      le:6.0578890144824982e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:182, quality:117., le:7.6576575636863708e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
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
                  - { var:5, quality:3.8981817626953125e+02,
                      le:3.0540382489562035e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:22., le:8.9560949802398682e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5554467773437500e+03,
                      le:8.3926010131835938e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:49, quality:2.6740048217773438e+02,
                      le:3.1619554647477344e-05 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:174., le:5.7272724807262421e-03 }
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
               splits:
                  - { var:14, quality:239., le:6.9050288200378418e-01 }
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
               splits:
                  - { var:21, quality:1.5357451171875000e+03,
                      le:3.0237269401550293e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:81, quality:1.3337373352050781e+02,
                      le:1.7776724416762590e-04 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:84, quality:198., le:1.8761726096272469e-04 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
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
               splits:
                  - { var:217, quality:181., le:2.0383203809615225e-04 }
            -
               depth: 2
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
                  - { var:21, quality:1.4490737304687500e+03,
                      le:3.0268347263336182e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.2142535400390625e+03,
                      le:6.9962060451507568e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:7.6039471435546875e+02,
                      le:5.7583087682723999e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5.5332226562500000e+02,
                      le:2.7948907017707825e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:6.7127703857421875e+02,
                      le:4.2321175336837769e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.4354968261718750e+02,
                      le:6.6101264953613281e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:3.6460089111328125e+02,
                      le:1.1870844755321741e-03 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:353., le:1.4524278044700623e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.8235261535644531e+02,
                      le:4.6126935631036758e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.1437207031250000e+02,
                      le:8.3727240562438965e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:1.3410256958007812e+02,
                      le:5.9961831569671631e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:6.8033332824707031e+01,
                      le:5.8212143182754517e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:60., le:5.9728360176086426e-01 }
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
               splits:
                  - { var:36, quality:15., le:7.4066050350666046e-02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.9307177734375000e+02,
                      le:5.8539509773254395e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.9362438964843750e+02,
                      le:6.1532640457153320e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:205., le:6.6395521163940430e-02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:9.2885095214843750e+02,
                      le:6.6251248121261597e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:32, quality:2.2026026916503906e+02,
                      le:3.1131699681282043e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:7.1074073791503906e+01,
                      le:3.4230921417474747e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:2.5083333969116211e+01,
                      le:5.0343248993158340e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:23., le:4.5655332505702972e-02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:12, quality:4.6994842529296875e+02,
                      le:9.0429067611694336e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:4.8645947265625000e+02,
                      le:7.5644319877028465e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:2.7057142257690430e+01,
                      le:1.6423357650637627e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:46., le:6.9182491302490234e-01 }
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
                  - { var:0, quality:1.7540656738281250e+03,
                      le:7.0217490196228027e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.5018389892578125e+02,
                      le:2.8382690623402596e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:3.7984710693359375e+02,
                      le:1.9834939390420914e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:399., le:3.5100281238555908e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.5581652832031250e+02,
                      le:4.5533102005720139e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:422., le:6.6761672496795654e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.7035600585937500e+03,
                      le:3.1543750083073974e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.7802117919921875e+03,
                      le:7.7771168434992433e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:73, quality:1673., le:1.4216084964573383e-03 }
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
               splits:
                  - { var:169, quality:3.1330718994140625e+02,
                      le:3.4850349184125662e-03 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:153., le:1.7381686484441161e-03 }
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
                  - { var:45, quality:1.4176193847656250e+03,
                      le:1.0018032480729744e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.4132357177734375e+03,
                      le:8.8347572088241577e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:217, quality:4.9437268066406250e+02,
                      le:2.0383203809615225e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:3.8346047973632812e+02,
                      le:7.8477704524993896e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.8249249267578125e+02,
                      le:7.3344016075134277e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.8764624023437500e+02,
                      le:4.4604256749153137e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:69, quality:3.8609487915039062e+02,
                      le:1.6735537350177765e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:70, quality:3.8770587158203125e+02,
                      le:1.9749216735363007e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.9039999389648438e+02,
                      le:2.3501205444335938e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:3.8893649291992188e+02,
                      le:1.8840476404875517e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:3.7113052368164062e+02,
                      le:5.7678627967834473e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:362., le:3.9840638637542725e-03 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:16., le:3.2142858952283859e-02 }
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:27., le:5.8596879243850708e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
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
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.5769297790527344e+02,
                      le:1.5085535123944283e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:4.2631580352783203e+01,
                      le:1.1922106146812439e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:60, quality:1.7133333206176758e+01,
                      le:1.2112403055652976e-04 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:15., le:1.8711835145950317e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 5.
               norm_class_idx: 5
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.4315237426757812e+02,
                      le:8.8121169805526733e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.4168817138671875e+02,
                      le:1.0504808425903320e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.9047618865966797e+01,
                      le:7.9229980707168579e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:3., le:2.2987768054008484e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.7799999237060547e+01,
                      le:1.7408050596714020e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:10., le:6.8944108486175537e-01 }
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
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:1.5786885070800781e+02,
                      le:5.3362369537353516e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:3.9542221069335938e+01,
                      le:2.9656801372766495e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:25., le:4.2784888297319412e-02 }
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
               splits:
                  - { var:228, quality:2.1655172348022461e+01,
                      le:6.9637881824746728e-04 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:6.0096153259277344e+01,
                      le:4.9477350711822510e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:7.5652107238769531e+01,
                      le:2.1737154573202133e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:57., le:5.2422627806663513e-02 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:3.7736843109130859e+01,
                      le:9.4928480684757233e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:19., le:5.7339414954185486e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.0493442535400391e+02,
                      le:4.0331073105335236e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.0383838653564453e+02,
                      le:7.9545453190803528e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:9.3152175903320312e+01,
                      le:1.0504202218726277e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:9.0666664123535156e+01,
                      le:9.5527237653732300e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:2., le:4.7801146283745766e-03 }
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
                  - { var:0, quality:1.7341385498046875e+03,
                      le:6.7958950996398926e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3.9852380371093750e+02,
                      le:3.2989865541458130e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:1.1987837982177734e+02,
                      le:5.9052944183349609e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.0262259674072266e+02,
                      le:3.5400833003222942e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:118., le:6.4565563201904297e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:30., le:1.0166666656732559e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1404., le:6.4057916402816772e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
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
                  - { var:1, quality:1.8660217285156250e+03,
                      le:5.6769371032714844e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.2861236572265625e+02,
                      le:7.7530485391616821e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.7046343994140625e+02,
                      le:6.4839613437652588e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:3.2271179199218750e+02,
                      le:1.4204545877873898e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.3644320678710938e+02,
                      le:2.5547519326210022e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.4420989990234375e+02,
                      le:2.8374236077070236e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:343., le:9.6743208169937134e-01 }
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
                  - { var:22, quality:18., le:4.9794238805770874e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.5966666221618652e+01,
                      le:6.1190730333328247e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.0666666984558105e+01,
                      le:2.8334820643067360e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:3., le:4.9531787633895874e-01 }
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
                  - { var:6, quality:7., le:7.4421894550323486e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:4.5000000000000000e+00,
                      le:7.4996608495712280e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4., le:1.1908831596374512e+00 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.7488122558593750e+02,
                      le:6.0616992413997650e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.7900354003906250e+02,
                      le:4.3083123862743378e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.6401263427734375e+02,
                      le:7.5962626934051514e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:158., le:3.0364640057086945e-02 }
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
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:2.0178572082519531e+02,
                      le:3.7710711359977722e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:28., le:4.9380803108215332e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:2.0900048828125000e+03,
                      le:7.0957422256469727e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:412., le:3.2870763540267944e-01 }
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
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.5102298583984375e+03,
                      le:1.5088653564453125e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:611., le:3.3292123675346375e-01 }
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
                  - { var:13, quality:1.3608793945312500e+03,
                      le:7.2245562076568604e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:7.2459033203125000e+02,
                      le:4.7102802991867065e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:7.8512097167968750e+02,
                      le:6.3284285366535187e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.8838784790039062e+02,
                      le:9.2799538373947144e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:2.4535226440429688e+02,
                      le:7.9526746273040771e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:112, quality:4.3142856597900391e+01,
                      le:3.4013604745268822e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:7., le:1.0714286006987095e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:2.3640031433105469e+02,
                      le:4.9114838242530823e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:222., le:2.7826350182294846e-02 }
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
               splits:
                  - { var:34, quality:1.7666666030883789e+01,
                      le:1.2398486956954002e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:12., le:9.9805068969726562e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.3100793457031250e+02,
                      le:1.1076922416687012e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.1641074371337891e+02,
                      le:9.5513653755187988e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:9.2021507263183594e+01,
                      le:8.1395220756530762e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:9.1090911865234375e+01,
                      le:8.8909482955932617e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:22., le:3.8952801376581192e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.3242424011230469e+01,
                      le:3.3213146030902863e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:33., le:6.1242513358592987e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:28., le:5.7171013206243515e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.6533023071289062e+02,
                      le:4.5162320137023926e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.9940747070312500e+02,
                      le:6.2892931699752808e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.0984393310546875e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.8057501220703125e+02,
                      le:3.2441996037960052e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:2.4107316589355469e+02,
                      le:4.5503739267587662e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4200827026367188e+02,
                      le:5.4070514440536499e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4., le:2.6030413806438446e-02 }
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
                  - { var:5, quality:242., le:6.4231500029563904e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.4635945129394531e+02,
                      le:5.8441722393035889e-01 }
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
                  - { var:182, quality:5.0101696014404297e+01,
                      le:2.8437501192092896e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:5.7040817260742188e+01,
                      le:5.3826862573623657e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:48., le:9.7151517868041992e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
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
               splits:
                  - { var:1, quality:64., le:6.2174402177333832e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.5645161437988281e+02,
                      le:9.4531250000000000e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:1.6600000381469727e+01,
                      le:1.0892857313156128e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.0500000000000000e+01,
                      le:4.8467981815338135e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:9.6000003814697266e+00,
                      le:2.0833334419876337e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:5., le:3.3040976524353027e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:12., le:6.5602535009384155e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:8., le:5.2567929029464722e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:180, quality:7.7676824951171875e+02,
                      le:4.1181454434990883e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:8.6695013427734375e+02,
                      le:4.9380803108215332e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:8.3986572265625000e+02,
                      le:5.8725893497467041e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:8.8554998779296875e+02,
                      le:3.7646509706974030e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:3.4500000000000000e+01,
                      le:8.9181178808212280e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:32., le:4.9173554778099060e-01 }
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
                  - { var:13, quality:8., le:7.4685108661651611e-01 }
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
                  - { var:113, quality:60., le:5.5104617029428482e-02 }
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
                  - { var:3, quality:8.6666669845581055e+00,
                      le:8.7336599826812744e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:3., le:4.0155386924743652e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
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
                  - { var:0, quality:1.7724300537109375e+03,
                      le:7.0601627230644226e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8.1984429931640625e+02,
                      le:6.4656209945678711e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.7169897460937500e+02,
                      le:3.4610554575920105e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:164, quality:3.5724935913085938e+02,
                      le:3.1185031402856112e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.6153887939453125e+02,
                      le:9.5544874668121338e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.6033334350585938e+02,
                      le:7.7245062589645386e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:6., le:5.4907405376434326e-01 }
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
               splits:
                  - { var:13, quality:1.4111110687255859e+01,
                      le:6.2313520908355713e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2166666984558105e+01,
                      le:3.5474628210067749e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:7.8000001907348633e+00,
                      le:2.3797969333827496e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:6.2500000000000000e+00,
                      le:6.9060776149854064e-04 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:5.1428570747375488e+00,
                      le:9.9824333190917969e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:228, quality:5.6666665077209473e+00,
                      le:6.9637881824746728e-04 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3., le:4.4126313924789429e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.2966381835937500e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.3024090576171875e+02,
                      le:5.2927947044372559e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.7751760864257812e+02,
                      le:2.6571762561798096e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.0052374267578125e+02,
                      le:8.8606572151184082e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:6.0479999542236328e+01,
                      le:6.2919700145721436e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:2.1444444656372070e+01,
                      le:4.9850744009017944e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:18., le:7.0532292127609253e-01 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:358., le:7.2925925254821777e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:8.0923080444335938e+01,
                      le:6.0232877731323242e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:5.5454544067382812e+01,
                      le:2.7875933796167374e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:17., le:6.0892075300216675e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.3636363983154297e+01,
                      le:6.3505423069000244e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:9.2222223281860352e+00,
                      le:6.6614580154418945e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:9., le:4.5260888338088989e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0334354400634766e+02,
                      le:6.2731480598449707e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:5.7035087585449219e+01,
                      le:2.0499354228377342e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:57., le:7.2094684839248657e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.0111110687255859e+01,
                      le:7.5842595100402832e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:18., le:5.1179736852645874e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:5.5922412872314453e+01,
                      le:8.9274418354034424e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:17., le:7.0625531673431396e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.4199999809265137e+01,
                      le:8.5777294635772705e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:10., le:1.1429150402545929e-01 }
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
               splits:
                  - { var:13, quality:5.2156864166259766e+01,
                      le:6.1140978336334229e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.9040000915527344e+01,
                      le:4.6691678464412689e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:4.8044445037841797e+01,
                      le:6.3856958877295256e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:45., le:5.3826862573623657e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:120, quality:1.5029787597656250e+03,
                      le:1.9794140825979412e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:53, quality:1.5719371337890625e+03,
                      le:6.0915894806385040e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:9.5148577880859375e+02,
                      le:5.6777629069983959e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:31, quality:597., le:2.3594181984663010e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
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
                  - { var:67, quality:1.2321048583984375e+03,
                      le:5.9185607824474573e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:116, quality:1.2325223388671875e+03,
                      le:1.0730912908911705e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:49, quality:1.2552519531250000e+03,
                      le:5.1722032949328423e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:30, quality:1.3496511230468750e+03,
                      le:3.7946429103612900e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:1.3221895751953125e+03,
                      le:6.8990743160247803e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:5.3964093017578125e+02,
                      le:9.2852813005447388e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:4.7011456298828125e+02,
                      le:8.6666770279407501e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:4.3380737304687500e+02,
                      le:2.8069782257080078e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:3.7692517089843750e+02,
                      le:8.8583308458328247e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:3.7100537109375000e+02,
                      le:2.8443980216979980e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:3.7003921508789062e+02,
                      le:8.9375329017639160e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:4.9400001525878906e+01,
                      le:8.2046782970428467e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 5.
               norm_class_idx: 5
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.5333333015441895e+01,
                      le:1.8514344096183777e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:69, quality:15., le:3.2965758442878723e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:8.2468750000000000e+01,
                      le:5.5053085088729858e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:9.3606155395507812e+01,
                      le:9.9722988903522491e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:69, quality:7.7440002441406250e+01,
                      le:2.7258200570940971e-02 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:75., le:7.2385346889495850e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:25., le:9.3181818723678589e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:52., le:7.8979901969432831e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:3.7813953399658203e+01,
                      le:5.7681167125701904e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.2043289184570312e+01,
                      le:4.0412716567516327e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.9333333969116211e+01,
                      le:6.7112617194652557e-02 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
               splits:
                  - { var:54, quality:2.8029678344726562e+02,
                      le:5.3125590085983276e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.6956747436523438e+02,
                      le:4.2657367885112762e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.3028947448730469e+02,
                      le:6.0636574029922485e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:6.3496501922607422e+01,
                      le:6.9735007127746940e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:5.7500000000000000e+01,
                      le:2.9497887007892132e-03 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:58., le:7.4752151966094971e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:11., le:1.5448076883330941e-03 }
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
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:4.9058822631835938e+01,
                      le:1.0991607606410980e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:3.0236110687255859e+01,
                      le:1.6956904530525208e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:16., le:8.8403260707855225e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.2268503570556641e+02,
                      le:1.9855106249451637e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.0252531433105469e+02,
                      le:5.3335674107074738e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:79., le:5.5689979344606400e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:48., le:5.7019613683223724e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.2021295166015625e+03,
                      le:7.0135608315467834e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:1.2713043212890625e+02,
                      le:1.3241524994373322e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:55, quality:9.2330749511718750e+01,
                      le:4.7801146283745766e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:9.4020065307617188e+01,
                      le:1.3561525940895081e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:7.7571426391601562e+01,
                      le:9.5252525806427002e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:117, quality:7., le:2.9365080595016479e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.0272727966308594e+01,
                      le:9.1525727510452271e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:22., le:9.0118396282196045e-01 }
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
               splits:
                  - { var:19, quality:9., le:1.5219922363758087e-01 }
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
               splits:
                  - { var:0, quality:1.1580869140625000e+03,
                      le:1.0870528221130371e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:23., le:2.9363682866096497e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 8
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.1734960937500000e+02,
                      le:2.8374236077070236e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:1.6390502929687500e+02,
                      le:4.7962170839309692e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:179., le:1.4829682186245918e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.5707142639160156e+02,
                      le:3.0184227228164673e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:28., le:9.2508278787136078e-02 }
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
                  - { var:7, quality:1.8001621093750000e+03,
                      le:9.2980295419692993e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.7793883056640625e+03,
                      le:8.6550273001194000e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:47, quality:1.5856568603515625e+03,
                      le:7.5427424162626266e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.6212955322265625e+03,
                      le:6.7273569107055664e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:4.5576225280761719e+01,
                      le:2.8350144624710083e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:26., le:3.7792727351188660e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:4.4506629943847656e+01,
                      le:4.1711872816085815e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:2.6600000381469727e+01,
                      le:5.1017439365386963e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:5., le:5.5952382087707520e-01 }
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
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:66, quality:26., le:5.9382421895861626e-03 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1609., le:4.8702426254749298e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.5888702392578125e+02,
                      le:9.2263543605804443e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:4.8092987060546875e+02,
                      le:4.8991475254297256e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.0610256958007812e+02,
                      le:8.6018520593643188e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.0613333129882812e+02,
                      le:4.8080082982778549e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:15., le:3.5180054605007172e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:3.1555200195312500e+02,
                      le:6.1938488483428955e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.0808928680419922e+02,
                      le:6.2012620270252228e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.0429906463623047e+02,
                      le:6.3064157962799072e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:180, quality:9.9319999694824219e+01,
                      le:3.0674845911562443e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:9.8400001525878906e+01,
                      le:8.9383518695831299e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.3139605712890625e+02,
                      le:7.4832057952880859e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.4213113403320312e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:4.2059695434570312e+02,
                      le:1.4433701336383820e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.5293287658691406e+02,
                      le:7.4236309528350830e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6.7444442749023438e+01,
                      le:6.2629306316375732e-01 }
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
               splits:
                  - { var:2, quality:1.6178723144531250e+02,
                      le:4.1125454008579254e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:62, quality:7.0215057373046875e+01,
                      le:1.5387831954285502e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:7.7915580749511719e+01,
                      le:7.0965605974197388e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:7.3106666564941406e+01,
                      le:6.6515153646469116e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:7.3027023315429688e+01,
                      le:4.2348712682723999e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:7.2333335876464844e+01,
                      le:5.6324219703674316e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
               splits:
                  - { var:53, quality:1.4285714149475098e+01,
                      le:4.1429898142814636e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:33, quality:5.5000000000000000e+00,
                      le:6.8681320408359170e-04 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:4., le:5.9675805270671844e-02 }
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
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.0026865386962891e+02,
                      le:3.1959906220436096e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:67., le:1.1297454126179218e-02 }
            -
               depth: 6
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
               splits:
                  - { var:14, quality:189., le:-2.5527009367942810e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.9564826660156250e+03,
                      le:7.4455583095550537e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:46, quality:6.4282006835937500e+02,
                      le:3.6949451896362007e-05 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.3308319091796875e+02,
                      le:2.8374236077070236e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.9445812988281250e+02,
                      le:6.8318182229995728e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7., le:3.5215526819229126e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.0400500488281250e+02,
                      le:5.0310921669006348e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:3.9701168823242188e+02,
                      le:9.9442148208618164e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:132, quality:1.6910527038574219e+02,
                      le:2.3661202285438776e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:1.7285715103149414e+01,
                      le:8.8493824005126953e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:7., le:1.5595437958836555e-02 }
            -
               depth: 9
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.6037689208984375e+02,
                      le:6.3434499502182007e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:30, quality:2.7106286621093750e+02,
                      le:3.7816844880580902e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:1.2420915985107422e+02,
                      le:5.9878700971603394e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:1.4403999328613281e+02,
                      le:3.1291484832763672e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:2.3090909957885742e+01,
                      le:8.2461297512054443e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:21., le:6.1536026000976562e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.8545454025268555e+01,
                      le:6.5783768892288208e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:11., le:9.0300244092941284e-01 }
            -
               depth: 8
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.2918865966796875e+02,
                      le:5.0074614584445953e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:3.9103720092773438e+02,
                      le:1.0460250778123736e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:215., le:1.4552238583564758e-01 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:1.7744000244140625e+02,
                      le:5.6250429153442383e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:1.6820359802246094e+02,
                      le:4.5647993683815002e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:33, quality:1.5813623046875000e+02,
                      le:1.5304496046155691e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:2.4630311584472656e+02,
                      le:5.3152531385421753e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.3822033691406250e+02,
                      le:1.9299703836441040e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.3416157531738281e+02,
                      le:2.9625196009874344e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.0050000000000000e+02,
                      le:1.3605874776840210e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:5.7828571319580078e+01,
                      le:3.1458422541618347e-02 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:132., le:1.5109702944755554e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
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
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1.5810770263671875e+03,
                      le:3.8357275724411011e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5678079833984375e+03,
                      le:1.0198290646076202e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:1.4655555725097656e+02,
                      le:9.2190885916352272e-03 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:9., le:8.2737326622009277e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.3785012207031250e+03,
                      le:3.4319120645523071e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.6306068115234375e+03,
                      le:4.1858416795730591e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:152, quality:1.5071433105468750e+03,
                      le:7.8771170228719711e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.6445147705078125e+03,
                      le:1.1740832030773163e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:1.5076193847656250e+03,
                      le:9.9532675743103027e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.4864757080078125e+03,
                      le:2.9934732243418694e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1097., le:6.9935008883476257e-02 }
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
               splits:
                  - { var:9, quality:4.8516876220703125e+02,
                      le:9.3079507350921631e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:448., le:6.7011177539825439e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.4609756469726562e+01,
                      le:6.1463877558708191e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:3.9086956024169922e+01,
                      le:1.2666635215282440e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:164, quality:23., le:1.4448398351669312e-01 }
            -
               depth: 10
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
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:85, quality:3.8955767822265625e+02,
                      le:9.2190885916352272e-03 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:2.7922222900390625e+02,
                      le:6.3507390022277832e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:9., le:6.5616797655820847e-03 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.5178723144531250e+02,
                      le:3.9282038807868958e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:188., le:6.1884365975856781e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:4.9839544677734375e+02,
                      le:1.6099239885807037e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.1736416625976562e+02,
                      le:8.3327448368072510e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.5129382324218750e+02,
                      le:7.6949721574783325e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:7.2050003051757812e+01,
                      le:7.9447716474533081e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:72., le:6.9030597805976868e-02 }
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
               splits:
                  - { var:0, quality:10., le:7.4042014777660370e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:9.5985435485839844e+01,
                      le:1.9780568778514862e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4., le:6.1367201805114746e-01 }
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
               splits:
                  - { var:35, quality:9.5313728332519531e+01,
                      le:9.9825847148895264e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:9.6461540222167969e+01,
                      le:7.6482570171356201e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:112, quality:3.3542147827148438e+02,
                      le:8.0071175470948219e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.0139456176757812e+02,
                      le:7.3863679170608521e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.0585705566406250e+02,
                      le:9.0571427345275879e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:71, quality:1.5333333015441895e+01,
                      le:1.1814346164464951e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:87, quality:6., le:2.0158730447292328e-01 }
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
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.9776339721679688e+02,
                      le:9.0277779102325439e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4., le:1.0919117927551270e+00 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.0030786132812500e+02,
                      le:8.3761727809906006e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:14., le:4.7200292348861694e-02 }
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
               splits:
                  - { var:55, quality:2.9510595703125000e+02,
                      le:2.8688002377748489e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:2.9420126342773438e+02,
                      le:4.7417357563972473e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.5211465454101562e+02,
                      le:1.0883871316909790e+00 }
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
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:21, quality:1.9782608032226562e+01,
                      le:1.4925373252481222e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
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
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:3.1994406127929688e+02,
                      le:2.1220970898866653e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.7817483520507812e+02,
                      le:1.3250000476837158e+00 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:53., le:6.4770156145095825e-01 }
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
                  - { var:5, quality:1.7929417724609375e+03,
                      le:5.8052714914083481e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:6.6176770019531250e+02,
                      le:3.4115787129849195e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:5.6251684570312500e+02,
                      le:1.3602940738201141e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:5.1380212402343750e+02,
                      le:1.1092437058687210e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5052407836914062e+02,
                      le:4.4567033648490906e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:2.9108767700195312e+02,
                      le:4.4772958755493164e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:46., le:7.0044362545013428e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:132, quality:3.1295321655273438e+02,
                      le:1.7361163627356291e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:2.4381208801269531e+02,
                      le:3.6461561918258667e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:12., le:1.0792393982410431e-01 }
            -
               depth: 9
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
               splits:
                  - { var:2, quality:251., le:3.1517062336206436e-02 }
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
                  - { var:18, quality:1.1861176300048828e+02,
                      le:4.4897493720054626e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:85., le:8.1187534332275391e-01 }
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
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:101., le:3.8669043779373169e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.9673750305175781e+02,
                      le:9.0636301040649414e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.1230187988281250e+02,
                      le:6.0554169118404388e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:106., le:4.8839181661605835e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:2.1769229888916016e+01,
                      le:5.0599418580532074e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:26., le:5.2647554874420166e-01 }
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
                  - { var:16, quality:2088., le:6.8676602840423584e-01 }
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
                  - { var:35, quality:1.5395400390625000e+03,
                      le:8.2786366343498230e-02 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:570., le:6.5624907612800598e-02 }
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
                  - { var:37, quality:1.7055456542968750e+03,
                      le:5.6700003147125244e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.6350369262695312e+02,
                      le:8.8248527050018311e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:3.9911273193359375e+02,
                      le:5.5053085088729858e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:71, quality:3.1555432128906250e+02,
                      le:2.3386342218145728e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:3.7514294433593750e+02,
                      le:4.3575102090835571e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:3.0471633911132812e+02,
                      le:3.4319120645523071e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.1192468261718750e+02,
                      le:1.3674369454383850e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.8700708007812500e+02,
                      le:6.7778086662292480e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:282., le:4.3779905885457993e-02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:59., le:7.5057735666632652e-03 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:124., le:8.1741768121719360e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.3613139343261719e+02,
                      le:2.8350919485092163e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:78., le:8.8121581077575684e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.0152140808105469e+02,
                      le:4.8392787575721741e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1930980682373047e+02,
                      le:6.3275468349456787e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:8.1099998474121094e+01,
                      le:8.5156303644180298e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:62, quality:7.6112678527832031e+01,
                      le:6.2972289742901921e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:71., le:5.6444905698299408e-02 }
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
               splits:
                  - { var:3, quality:4.9040000915527344e+01,
                      le:7.6181727647781372e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.8133335113525391e+01,
                      le:6.7716240882873535e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.3250000000000000e+01,
                      le:2.8525877743959427e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:8., le:4.7221120446920395e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:1.3237561035156250e+02,
                      le:6.4102566102519631e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:205., le:6.1158932745456696e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:8., le:6.3602691888809204e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.4812916259765625e+03,
                      le:5.4548585414886475e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5214154052734375e+03,
                      le:6.3249015808105469e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.4684840087890625e+03,
                      le:6.2971866130828857e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:2.2721519470214844e+02,
                      le:1.8335780501365662e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:2.1628254699707031e+02,
                      le:6.9449973106384277e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:7.2031250000000000e+01,
                      le:4.1213192045688629e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:64., le:8.8356673717498779e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:163., le:6.7833930253982544e-02 }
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
               splits:
                  - { var:14, quality:18., le:6.1173975467681885e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1244., le:4.2011819779872894e-02 }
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
                  - { var:4, quality:58., le:7.9240143299102783e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:1.1102631378173828e+02,
                      le:2.6970660686492920e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:76., le:4.9176266789436340e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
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
                  - { var:4, quality:1.9417864990234375e+03,
                      le:7.4470061063766479e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.1472113037109375e+02,
                      le:7.4260801076889038e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:5.2142962646484375e+02,
                      le:5.6357100605964661e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.9024700927734375e+02,
                      le:6.3072955608367920e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:5.0411694335937500e+02,
                      le:3.2259693834930658e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.7550360107421875e+02,
                      le:6.0654703527688980e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.6018365478515625e+02,
                      le:9.0301752090454102e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:98., le:9.0339523553848267e-01 }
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
               splits:
                  - { var:5, quality:1.7147154235839844e+02,
                      le:5.6503035128116608e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:148., le:5.4200863838195801e-01 }
            -
               depth: 8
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
                  - { var:10, quality:47., le:8.7305194139480591e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:3.8030767822265625e+02,
                      le:8.1418216228485107e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:2.4166666030883789e+01,
                      le:6.5217390656471252e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:12., le:5.5699497461318970e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:120, quality:147., le:1.9928258843719959e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:12, quality:4.3344445800781250e+02,
                      le:7.3558080196380615e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:450., le:5.5555556900799274e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.5671774902343750e+03,
                      le:4.7180506587028503e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.5660203857421875e+03,
                      le:9.8069496452808380e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1.5616781005859375e+03,
                      le:3.8357275724411011e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1566., le:5.2242435514926910e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:3., le:1.2923105061054230e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:77, quality:1.6375000000000000e+01,
                      le:3.8571317418245599e-05 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:15., le:7.9632180929183960e-01 }
            -
               depth: 4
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
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.8208166503906250e+03,
                      le:5.6768730282783508e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.2999395751953125e+02,
                      le:4.7876781225204468e-01 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.9054150390625000e+02,
                      le:4.8863813281059265e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:4.0111416625976562e+02,
                      le:6.4929330348968506e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:228, quality:2.8188644409179688e+02,
                      le:6.9735007127746940e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:2.7926513671875000e+02,
                      le:6.4655174501240253e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.4505555725097656e+02,
                      le:6.0493171215057373e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:12., le:3.4256055951118469e-01 }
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
               splits:
                  - { var:19, quality:2.4021600341796875e+02,
                      le:1.4308921992778778e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:247., le:6.4704883098602295e-01 }
            -
               depth: 9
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.5084248352050781e+02,
                      le:6.4162719249725342e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.3726026916503906e+02,
                      le:1.4948133379220963e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.3633987426757812e+02,
                      le:6.9348129909485579e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.1701709747314453e+02,
                      le:4.2975075542926788e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.1506060791015625e+02,
                      le:5.4289007186889648e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:33., le:5.4972243309020996e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:2.3428571701049805e+01,
                      le:2.5821411982178688e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.9250000000000000e+01,
                      le:9.4920635223388672e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:8., le:7.3286539316177368e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:6., le:4.6729972958564758e-01 }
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
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:30., le:4.7356851398944855e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.6200000762939453e+01,
                      le:6.7131245136260986e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:10., le:2.0943708717823029e-01 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:3.9635842895507812e+02,
                      le:4.1508927941322327e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:3.9614785766601562e+02,
                      le:2.4432989954948425e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:2.1645788574218750e+02,
                      le:9.9846118688583374e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.3333494567871094e+02,
                      le:3.3947061747312546e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:132, quality:3.4333332061767578e+01,
                      le:1.3661201810464263e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:42., le:6.7692309617996216e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.7815853881835938e+02,
                      le:4.9491915106773376e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.5814753723144531e+02,
                      le:5.6606177240610123e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:122., le:7.3361784219741821e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.8655086669921875e+03,
                      le:1.1310701072216034e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:1493., le:3.8198515772819519e-01 }
            -
               depth: 3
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
               splits:
                  - { var:35, quality:604., le:5.6307429075241089e-01 }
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
                  - { var:61, quality:1.5652569580078125e+03,
                      le:8.0911200493574142e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.4500860595703125e+03,
                      le:9.4217592477798462e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.4782448730468750e+03,
                      le:2.9103553295135498e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:1.5387285156250000e+03,
                      le:2.0383203809615225e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1.3772421875000000e+03,
                      le:2.9424238018691540e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.3663636474609375e+03,
                      le:7.0601627230644226e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.0436363220214844e+01,
                      le:6.9179892539978027e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.2660659790039062e+01,
                      le:4.6556409448385239e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:112, quality:3.4333332061767578e+01,
                      le:6.4625851809978485e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:6., le:9.1479994356632233e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.2909090995788574e+01,
                      le:1.2167366594076157e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:7., le:1.1996678262948990e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:8., le:7.4313163757324219e-01 }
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
               depth: 7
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
               splits:
                  - { var:8, quality:1.1790209960937500e+02,
                      le:5.7439023256301880e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.1419433593750000e+02,
                      le:8.9754825830459595e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.2114378356933594e+02,
                      le:1.9471061229705811e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:8.3690818786621094e+01,
                      le:5.8340537361800671e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:1.1276056671142578e+02,
                      le:2.1726481616497040e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:167, quality:6.5098358154296875e+01,
                      le:3.9032005588524044e-04 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:8.1396141052246094e+01,
                      le:6.4435023069381714e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.7041667938232422e+01,
                      le:-5.4979538917541504e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.6133335113525391e+01,
                      le:5.6593382358551025e-01 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.3769229888916016e+01,
                      le:-6.6586613655090332e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:2.4095237731933594e+01,
                      le:1.1180925369262695e-01 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:21., le:9.6392977237701416e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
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
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:4.5506172180175781e+01,
                      le:8.4190838038921356e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:4.2102565765380859e+01,
                      le:9.9763631820678711e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.8357494354248047e+01,
                      le:6.6091954708099365e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.7130435943603516e+01,
                      le:5.0577020645141602e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.0166667938232422e+01,
                      le:5.3220272064208984e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:8.6857147216796875e+00,
                      le:2.6230040937662125e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5., le:6.7401176691055298e-01 }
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
               splits:
                  - { var:1, quality:7., le:4.7169055789709091e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:2.7071428298950195e+01,
                      le:9.9844700098037720e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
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
               splits:
                  - { var:71, quality:2.2625135803222656e+02,
                      le:2.8868360095657408e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:2.7065414428710938e+02,
                      le:4.9121093750000000e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.2357471466064453e+02,
                      le:3.0704196542501450e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:8.5333335876464844e+01,
                      le:3.7362879514694214e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5., le:3.3346891403198242e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:34., le:5.6465797126293182e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.3625616455078125e+02,
                      le:6.0616992413997650e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:4.0489474487304688e+02,
                      le:6.4602243900299072e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:38., le:2.2007042542099953e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:69, quality:9.9232879638671875e+01,
                      le:1.1670313775539398e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:40, quality:9.8343284606933594e+01,
                      le:8.8745458051562309e-03 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.1412281036376953e+02,
                      le:5.7388490438461304e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:66, quality:9.4160713195800781e+01,
                      le:6.8306009052321315e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.0247169494628906e+02,
                      le:2.6573717594146729e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0433333587646484e+02,
                      le:7.1401751041412354e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:6., le:8.2643425464630127e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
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
                  - { var:38, quality:1.5043084716796875e+03,
                      le:3.8272988796234131e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.6108687744140625e+03,
                      le:8.9834526181221008e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:1.5813923339843750e+03,
                      le:3.1131699681282043e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.5467216796875000e+03,
                      le:1.2670877575874329e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5469691162109375e+03,
                      le:9.4623774290084839e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.5858499755859375e+03,
                      le:7.0857131481170654e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:6.2435714721679688e+01,
                      le:6.9140446186065674e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:53., le:5.2481085062026978e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:2.0363636016845703e+01,
                      le:8.2781456876546144e-04 }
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
                  - { var:80, quality:4.2612243652343750e+01,
                      le:3.2573903445154428e-03 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:4.0086956024169922e+01,
                      le:3.5000659525394440e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:3.8380950927734375e+01,
                      le:6.8421888351440430e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.5545454978942871e+01,
                      le:5.1342201232910156e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:11., le:3.5954254865646362e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:1.5440596923828125e+03,
                      le:1.9562494754791260e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.3114285278320312e+02,
                      le:2.2351670265197754e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:7., le:5.6461513042449951e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.2932205200195312e+01,
                      le:6.0617721080780029e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.8804878234863281e+01,
                      le:6.7003369331359863e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:41., le:3.9510568976402283e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.0060662078857422e+02,
                      le:8.3255255222320557e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:31., le:6.5605771541595459e-01 }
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
               splits:
                  - { var:10, quality:77., le:4.0634921193122864e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:8, quality:3.1429629516601562e+02,
                      le:5.7939410209655762e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:10, quality:27., le:6.8432068824768066e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:4.1612155151367188e+02,
                      le:1.0330578079447150e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.8863128662109375e+02,
                      le:6.1213684082031250e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.3513638305664062e+02,
                      le:8.9055573940277100e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.0995388793945312e+02,
                      le:8.9526754617691040e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.4410737609863281e+02,
                      le:4.6860117465257645e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.4310072326660156e+02,
                      le:4.1364806890487671e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.3505796813964844e+02,
                      le:5.4910928010940552e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.3666667175292969e+02,
                      le:2.3723024874925613e-02 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:3., le:2.3321874439716339e-02 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:71, quality:2.1772500610351562e+02,
                      le:1.1025358689948916e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:2.3210667419433594e+02,
                      le:6.2839674949645996e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.1817955017089844e+02,
                      le:9.3178713321685791e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:2.1411764526367188e+02,
                      le:6.3520431518554688e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:68., le:4.9887251853942871e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:5., le:1.3120168447494507e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:4., le:4.0166682004928589e-01 }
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
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:1.4884193420410156e+02,
                      le:6.8399455631151795e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.0834959411621094e+02,
                      le:6.1034691333770752e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.7384141540527344e+02,
                      le:3.3795842528343201e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.1728018188476562e+02,
                      le:4.1650816798210144e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8101104736328125e+02,
                      le:1.2599999904632568e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:181., le:8.0839091539382935e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:4.0400001525878906e+01,
                      le:3.7385812401771545e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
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
               splits:
                  - { var:18, quality:4., le:5.0931376218795776e-01 }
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
               splits:
                  - { var:182, quality:1.8436923217773438e+02,
                      le:3.9314547181129456e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:184., le:1.4984406530857086e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:6.2704223632812500e+01,
                      le:5.1446282863616943e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:71., le:2.9576539993286133e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8039932861328125e+03,
                      le:5.6769371032714844e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.7034619140625000e+02,
                      le:9.0363252162933350e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:40, quality:5.5778723144531250e+02,
                      le:1.9692792557179928e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:4.8573318481445312e+02,
                      le:3.1917807459831238e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.0878979492187500e+02,
                      le:6.4836871623992920e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:8.0356063842773438e+01,
                      le:2.8988610953092575e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:96., le:1.8169011920690536e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.9330434799194336e+01,
                      le:3.9377287030220032e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:10., le:2.0451237261295319e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:17., le:4.7411620616912842e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:28, quality:7.1999998092651367e+00,
                      le:4.8232850432395935e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.4116076660156250e+02,
                      le:8.3206719160079956e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:226., le:3.9183299988508224e-02 }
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
                  - { var:18, quality:4.3643099975585938e+02,
                      le:6.1501371860504150e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.4942083740234375e+02,
                      le:6.0961687564849854e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.5503973388671875e+02,
                      le:8.2197529077529907e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.4709182739257812e+02,
                      le:6.6107225418090820e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:196., le:6.0654703527688980e-02 }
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
            -
               depth: 7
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:299., le:3.2517340034246445e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:2088., le:5.4815155267715454e-01 }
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
                  - { var:16, quality:1.5454139404296875e+03,
                      le:6.5644049644470215e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:637., le:2.4051250517368317e-01 }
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
                  - { var:6, quality:1.3955104980468750e+03,
                      le:7.7334737777709961e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:6.9003887939453125e+02,
                      le:-5.8665329217910767e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.9217279052734375e+02,
                      le:9.2263543605804443e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:6.6820050048828125e+02,
                      le:5.5318057537078857e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.4442861938476562e+02,
                      le:6.5330803394317627e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:2.6830572509765625e+02,
                      le:1.9478528201580048e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:87, quality:2.6695239257812500e+02,
                      le:2.5581395253539085e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.7100805664062500e+02,
                      le:3.1696844846010208e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.4615383911132812e+02,
                      le:2.0345047116279602e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:13., le:8.6044973134994507e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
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
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:8.2894737243652344e+01,
                      le:8.1736737489700317e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:1.2399999618530273e+01,
                      le:2.1929824724793434e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:7., le:3.5617935657501221e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:4.5000000000000000e+00,
                      le:3.4273210912942886e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4., le:6.7269331216812134e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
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
                  - { var:53, quality:3.9395608520507812e+02,
                      le:1.4227642118930817e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:307., le:4.2638200521469116e-01 }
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
                  - { var:54, quality:2.2313513183593750e+02,
                      le:6.1163151264190674e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.8044627380371094e+02,
                      le:3.2611590623855591e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:1.6352697753906250e+02,
                      le:9.6711801597848535e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.7038389587402344e+02,
                      le:3.7857979536056519e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:76., le:6.0506153106689453e-01 }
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
               splits:
                  - { var:2, quality:1.3482446289062500e+02,
                      le:4.1080981492996216e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0001979827880859e+02,
                      le:1.0900000333786011e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:9.9022468566894531e+01,
                      le:8.3194673061370850e-04 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:4.3362743377685547e+01,
                      le:1.5089907683432102e-03 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:4.3565216064453125e+01,
                      le:2.5739979743957520e-01 }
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
                  - { var:68, quality:12., le:2.1404484286904335e-03 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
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
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:9.9397998046875000e+02,
                      le:5.4687261581420898e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:8.5580131530761719e+01,
                      le:4.0948711335659027e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.9010452270507812e+01,
                      le:8.8363897800445557e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7., le:4.7619804739952087e-02 }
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
                  - { var:9, quality:3.7200000762939453e+01,
                      le:9.2519795894622803e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:3.6444442749023438e+01,
                      le:1.4072494208812714e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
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
                  - { var:10, quality:1.3558100585937500e+03,
                      le:7.1869397163391113e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.6859381103515625e+02,
                      le:6.3201093673706055e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.6175814819335938e+02,
                      le:8.8216394186019897e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:5.3134588623046875e+02,
                      le:4.3394222855567932e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:4.5135281372070312e+02,
                      le:7.7639752998948097e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:4.1798675537109375e+02,
                      le:3.8520187139511108e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:169, quality:3.6021636962890625e+02,
                      le:2.4780176579952240e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:3.3857144165039062e+02,
                      le:8.9133369922637939e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7., le:6.1509615182876587e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:1.3029411315917969e+02,
                      le:9.6428191661834717e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:1.3615385055541992e+01,
                      le:3.0447926372289658e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:2.2572404479980469e+02,
                      le:5.2612194849643856e-05 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:8, quality:42., le:6.3874149322509766e-01 }
            -
               depth: 6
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
                  - { var:169, quality:205., le:9.5628416165709496e-03 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:326., le:6.0609325766563416e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.1294519042968750e+02,
                      le:7.3439395427703857e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:71, quality:73., le:1.1025358689948916e-03 }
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
                  - { var:3, quality:1.3282364501953125e+03,
                      le:7.5420492887496948e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:31, quality:2.9917648315429688e+02,
                      le:2.7504912577569485e-03 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:117, quality:170., le:1.9756838679313660e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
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
                  - { var:16, quality:1.2492182617187500e+03,
                      le:8.3558785915374756e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:5.1118953704833984e+01,
                      le:2.1019108593463898e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:36, quality:17., le:4.6323701739311218e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:45., le:3.1513314694166183e-02 }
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
                  - { var:0, quality:1.3671817626953125e+03,
                      le:6.9971933960914612e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:8.7099182128906250e+01,
                      le:9.3822753429412842e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:46., le:2.6299375295639038e-01 }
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
                  - { var:133, quality:5.4793651580810547e+01,
                      le:8.4175082156434655e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:5.4724136352539062e+01,
                      le:2.5263157486915588e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:48, quality:2.0785715103149414e+01,
                      le:8.4033614257350564e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:28., le:8.0955600738525391e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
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
                  - { var:6, quality:1.2454793701171875e+03,
                      le:7.0220506191253662e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:4.6900906372070312e+02,
                      le:3.3252343535423279e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.3627005004882812e+02,
                      le:2.8374236077070236e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:180., le:8.1765532493591309e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.1933010101318359e+02,
                      le:5.1500406116247177e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:87., le:1.0244591534137726e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:64., le:8.9162254333496094e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7743315429687500e+03,
                      le:7.5352799892425537e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.3419787597656250e+02,
                      le:3.5961619019508362e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:38, quality:288., le:9.9167339503765106e-03 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.0925103759765625e+02,
                      le:4.7672137618064880e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:2.0001014709472656e+02,
                      le:8.2440477609634399e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:197., le:3.1772732734680176e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.1264129638671875e+02,
                      le:6.4460784196853638e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.1711645507812500e+02,
                      le:4.5763786882162094e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:3.6313586425781250e+02,
                      le:3.4363636374473572e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:368., le:4.1694408655166626e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.7206561279296875e+02,
                      le:4.1119839996099472e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.5919752502441406e+02,
                      le:3.6657270044088364e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.5611180114746094e+02,
                      le:2.2442987188696861e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:161., le:6.1184335500001907e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.2512783813476562e+02,
                      le:8.9212286472320557e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:41., le:8.4638315439224243e-01 }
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
               splits:
                  - { var:62, quality:1.0285217285156250e+02,
                      le:1.5348710585385561e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.0318181610107422e+02,
                      le:6.5971583127975464e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.2571428298950195e+01,
                      le:4.3539606034755707e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.4000000953674316e+00,
                      le:9.0728068351745605e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:99., le:4.8880934715270996e-01 }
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
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.4462513427734375e+03,
                      le:2.3696682183071971e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:5.4062609863281250e+02,
                      le:9.2190885916352272e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:444., le:-6.6808897256851196e-01 }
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
                  - { var:38, quality:1.5352685546875000e+03,
                      le:3.8322299718856812e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.7038681640625000e+03,
                      le:9.5608520507812500e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:4.5570144653320312e+02,
                      le:2.4395096115767956e-03 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:65, quality:345., le:2.2352612577378750e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1.5886585693359375e+03,
                      le:6.6900350153446198e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.5412972412109375e+03,
                      le:6.2981480360031128e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:3.4105661010742188e+02,
                      le:6.2603577971458435e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:8.6695655822753906e+01,
                      le:5.9486770629882812e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:5.6507690429687500e+01,
                      le:1.3565891981124878e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:5.7516128540039062e+01,
                      le:1.1855660378932953e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.8571430206298828e+01,
                      le:6.2609052658081055e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.3144617919921875e+03,
                      le:1.2217618525028229e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:5.7917639160156250e+02,
                      le:2.4837837554514408e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:5.9147015380859375e+02,
                      le:8.8036084175109863e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:5.7271429443359375e+02,
                      le:6.4920294284820557e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.7727272033691406e+01,
                      le:4.1346046328544617e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:64, quality:9.1999998092651367e+00,
                      le:9.0252707013860345e-04 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:10., le:6.0318738222122192e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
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
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:5.0095237731933594e+01,
                      le:6.1291381716728210e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.9399999618530273e+01,
                      le:6.8065702915191650e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:7.3985992431640625e+02,
                      le:1.6305473446846008e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:21., le:6.3116765022277832e-01 }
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
               splits:
                  - { var:28, quality:726., le:9.7156584262847900e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:80., le:1.9683729857206345e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:4.0271029663085938e+02,
                      le:1.9855106249451637e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.7040029907226562e+02,
                      le:9.2264956235885620e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:2.4572941589355469e+02,
                      le:4.6956658363342285e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:1.6012162780761719e+02,
                      le:7.4437465518712997e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.7098526000976562e+01,
                      le:8.7435340881347656e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.1409091949462891e+01,
                      le:5.9653031826019287e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.0066667556762695e+01,
                      le:1.3320265710353851e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.8166666030883789e+01,
                      le:9.2566132545471191e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.0333333015441895e+01,
                      le:7.4621212482452393e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:6., le:7.1583196520805359e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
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
               splits:
                  - { var:7, quality:5.8840000152587891e+01,
                      le:9.4531250000000000e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:4.6127658843994141e+01,
                      le:2.1929824724793434e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:4.5043479919433594e+01,
                      le:2.1650485694408417e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:45., le:7.0189070701599121e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.3859008789062500e+02,
                      le:3.8998819887638092e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:18., le:4.9199998378753662e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.4952346801757812e+02,
                      le:8.0054342746734619e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:3.3814285278320312e+02,
                      le:4.0669190883636475e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:7., le:-5.2103507518768311e-01 }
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
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:16., le:9.2058748006820679e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.9778822326660156e+02,
                      le:4.1650816798210144e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.0816363525390625e+02,
                      le:9.0751379728317261e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.0607339477539062e+02,
                      le:6.0394346714019775e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.0521621704101562e+02,
                      le:2.7615623548626900e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:37., le:8.2931411266326904e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:1.0613084411621094e+02,
                      le:4.1529110074043274e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.0566666412353516e+02,
                      le:5.1493239402770996e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3., le:8.9097529649734497e-01 }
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
                  - { var:24, quality:1.3066650390625000e+03,
                      le:1.9477990281302482e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.3466634521484375e+03,
                      le:7.3080903291702271e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:5.9369140625000000e+02,
                      le:5.4822349548339844e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:28, quality:270., le:1.0993326082825661e-02 }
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
                  - { var:0, quality:7.1679449462890625e+02,
                      le:7.0217490196228027e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.6976855468750000e+02,
                      le:4.5725863426923752e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:2.4460000610351562e+02,
                      le:5.9086591005325317e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:84, quality:2.8157461547851562e+02,
                      le:1.4662756584584713e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:2.6600787353515625e+02,
                      le:3.8793101906776428e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:254., le:7.8882348537445068e-01 }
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
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:2.1410824584960938e+02,
                      le:5.0644584000110626e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:102., le:6.0480535030364990e-02 }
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
                  - { var:1, quality:1.3440052795410156e+02,
                      le:5.1973022520542145e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.2367866516113281e+01,
                      le:3.7990584969520569e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:43., le:6.4473646879196167e-01 }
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
                  - { var:38, quality:2.6032258987426758e+01,
                      le:5.3764742612838745e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:31., le:1.0854241847991943e+00 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.1343227539062500e+03,
                      le:8.3318150043487549e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:3, quality:7.6800003051757812e+01,
                      le:7.6288312673568726e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:3.6666667461395264e+00,
                      le:1.6885966062545776e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:3., le:6.0975607484579086e-03 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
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
                  - { var:15, quality:1.1378380126953125e+03,
                      le:9.2798314988613129e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:1.1048658447265625e+03,
                      le:3.1436422467231750e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:26, quality:1.0749097900390625e+03,
                      le:3.2573289354331791e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.0324838867187500e+03,
                      le:1.6246595978736877e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.0342731933593750e+03,
                      le:8.9668703079223633e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.0340677490234375e+03,
                      le:8.9231574535369873e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1014., le:9.6369051933288574e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:3.6242424011230469e+01,
                      le:1.2865655124187469e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:33., le:9.0888887643814087e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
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
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8096694946289062e+02,
                      le:9.2758849263191223e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:9.4907028198242188e+01,
                      le:4.8968172632157803e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:49., le:5.6650999933481216e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:69, quality:72., le:6.1183780431747437e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:201, quality:3.9568041992187500e+02,
                      le:2.0251113164704293e-04 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:2.8851257324218750e+02,
                      le:3.2312148809432983e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:43., le:3.5119286179542542e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.0046154785156250e+02,
                      le:-4.5363909006118774e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:2.6290588378906250e+02,
                      le:7.7323868870735168e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.3800692749023438e+02,
                      le:9.7080540657043457e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:289., le:7.6376557350158691e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:6.5168678283691406e+01,
                      le:2.9987582564353943e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.9126983642578125e+01,
                      le:6.8755131959915161e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:63., le:9.0052914619445801e-01 }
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
                  - { var:33, quality:1.5434453125000000e+03,
                      le:5.6406363844871521e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.5144184570312500e+03,
                      le:8.8597714900970459e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.8503784179687500e+02,
                      le:8.5523808002471924e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:2.4419920349121094e+02,
                      le:8.4788250923156738e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:246., le:5.0987589359283447e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:180, quality:10., le:7.2674420662224293e-03 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.2198303222656250e+02,
                      le:5.0477570295333862e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:4.1589614868164062e+02,
                      le:1.3241524994373322e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:2.8584457397460938e+02,
                      le:6.4879238605499268e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:7.0663818359375000e+01,
                      le:1.2363834381103516e+00 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:6.4113975524902344e+01,
                      le:3.0201341956853867e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:128, quality:6.1272727966308594e+01,
                      le:8.8339223293587565e-04 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:6.0629032135009766e+01,
                      le:7.3084249161183834e-03 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:62., le:6.5217390656471252e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:4., le:6.5452498197555542e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:7.8571429252624512e+00,
                      le:1.5507811307907104e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.3333334922790527e+00,
                      le:9.8452377319335938e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.4600000381469727e+01,
                      le:6.5918368101119995e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:5., le:8.8294744491577148e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.8441143798828125e+02,
                      le:4.1311699897050858e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.9042953491210938e+02,
                      le:7.2157359123229980e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.9231320190429688e+02,
                      le:6.0872685909271240e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:2.8717022705078125e+02,
                      le:3.5519951581954956e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:47., le:6.1272948980331421e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:7., le:5.2606958150863647e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:48, quality:1.1301770019531250e+02,
                      le:2.3147242609411478e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.1150000000000000e+02,
                      le:6.6515153646469116e-01 }
            -
               depth: 9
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
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:1.7801116943359375e+02,
                      le:5.9594190120697021e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.7766667175292969e+02,
                      le:9.1025638580322266e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3., le:5.8962665498256683e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.4972363281250000e+03,
                      le:2.9089784622192383e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.3120915527343750e+03,
                      le:9.5271515846252441e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.3078496093750000e+03,
                      le:8.6574411392211914e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:85, quality:25., le:2.7519381046295166e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.3207646484375000e+03,
                      le:9.7399747371673584e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:17., le:9.2014980316162109e-01 }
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
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.7346240234375000e+02,
                      le:6.6540944576263428e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.8391207885742188e+02,
                      le:6.4841616153717041e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:2.7613513183593750e+02,
                      le:4.7791695594787598e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:3.3560607910156250e+01,
                      le:1.5340179204940796e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:84, quality:3.1153846740722656e+01,
                      le:1.4662756584584713e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:13., le:6.6437803208827972e-02 }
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
                  - { var:52, quality:4., le:3.4869823604822159e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:17., le:6.8703705072402954e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.6583587646484375e+02,
                      le:4.6344578266143799e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:164, quality:113., le:4.2016808874905109e-03 }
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
                  - { var:3, quality:63., le:9.2640274763107300e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:6., le:9.0277779102325439e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:459., le:3.3341526985168457e-01 }
            -
               depth: 2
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
                  - { var:0, quality:1.7938569335937500e+03,
                      le:7.2872146964073181e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.0318920898437500e+02,
                      le:4.8469405621290207e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:3.2184954833984375e+02,
                      le:8.2440477609634399e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:339., le:6.2484347820281982e-01 }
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
                  - { var:3, quality:5.6204748535156250e+02,
                      le:8.3248013257980347e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.4400952148437500e+02,
                      le:5.4124581813812256e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:1.5335249328613281e+02,
                      le:3.1523871421813965e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.1559210205078125e+02,
                      le:6.0913193225860596e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:39, quality:1.2207041931152344e+02,
                      le:7.4666567146778107e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:1.3054962158203125e+02,
                      le:1.5469095669686794e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:50., le:3.1179138459265232e-03 }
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
                  - { var:6, quality:4.6552102661132812e+02,
                      le:7.0739734172821045e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:61., le:8.2828283309936523e-01 }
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
                  - { var:182, quality:4.3563449096679688e+02,
                      le:1.9409282505512238e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.6518182373046875e+02,
                      le:6.4959013462066650e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.8202908325195312e+02,
                      le:6.0961687564849854e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.7111593627929688e+02,
                      le:2.9593816027045250e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:69., le:4.2270541191101074e-02 }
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
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1.9512601318359375e+03,
                      le:5.8189285919070244e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:72, quality:1.7674647216796875e+03,
                      le:3.9354583714157343e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:186, quality:1.6696796875000000e+03,
                      le:1.9500780035741627e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:168, quality:1.6633034667968750e+03,
                      le:1.1797089828178287e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:169, quality:1687., le:9.6456697210669518e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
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
                  - { var:10, quality:1.3995491943359375e+03,
                      le:7.1438819169998169e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:4.4798980712890625e+02,
                      le:1.3904074206948280e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.3851684570312500e+02,
                      le:3.0744113028049469e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:3.5147793579101562e+02,
                      le:9.6428191661834717e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:3.9635354614257812e+02,
                      le:4.9884684383869171e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.1250148010253906e+02,
                      le:1.6339285373687744e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.1671630859375000e+02,
                      le:6.0826689004898071e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:141., le:8.8444459438323975e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:260., le:4.3140804767608643e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:156., le:5.5059466511011124e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:3.4628604125976562e+02,
                      le:5.9477496892213821e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.7104167175292969e+02,
                      le:6.3554543256759644e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:48., le:8.0560684204101562e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:276., le:6.9086802005767822e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.2376544189453125e+03,
                      le:4.6871307492256165e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:1.3753800048828125e+03,
                      le:2.0383203809615225e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1.4584960937500000e+03,
                      le:1.8814407521858811e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.3653632812500000e+03,
                      le:1.4858906157314777e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1.3861105957031250e+03,
                      le:6.5217390656471252e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:1.3800360107421875e+03,
                      le:6.8287205696105957e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:69, quality:1.3762023925781250e+03,
                      le:2.2106799483299255e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.3425000000000000e+03,
                      le:6.1991967260837555e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:3., le:8.3550608158111572e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:43., le:6.7262333631515503e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:11., le:8.8611114025115967e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:125., le:6.8601536750793457e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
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
               splits:
                  - { var:39, quality:1.3736210632324219e+02,
                      le:2.1548368036746979e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:92., le:4.0975761413574219e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:9.8882354736328125e+01,
                      le:8.3146750926971436e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:39, quality:17., le:2.0030246675014496e-01 }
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.4972325439453125e+03,
                      le:3.8411337137222290e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:184, quality:1.3228417968750000e+03,
                      le:1.5926072373986244e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.5636092529296875e+03,
                      le:9.3114030361175537e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1.6265070800781250e+03,
                      le:4.1523233056068420e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:1.5290469970703125e+03,
                      le:2.1316921338438988e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1533., le:8.6904428899288177e-02 }
            -
               depth: 6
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
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:15, quality:182., le:3.6453771591186523e-01 }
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
                  - { var:14, quality:1.6664427185058594e+02,
                      le:8.8069903850555420e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:2.5438325500488281e+02,
                      le:7.4275791645050049e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:1.6914668273925781e+02,
                      le:8.7214097380638123e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.3771427154541016e+01,
                      le:8.1170934438705444e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:35., le:8.6909867823123932e-02 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:17, quality:4.3545455932617188e+01,
                      le:3.5951305180788040e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:166, quality:11., le:2.8491171076893806e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:1.3905714416503906e+02,
                      le:9.6682691574096680e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:140., le:6.4497552812099457e-02 }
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
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:51., le:9.9847066402435303e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:72., le:1.7762854695320129e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.3588116455078125e+02,
                      le:6.3072955608367920e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:4.5859100341796875e+02,
                      le:2.3291282355785370e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.0857922363281250e+02,
                      le:6.6757810115814209e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:8.5363639831542969e+01,
                      le:8.1640973687171936e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:66., le:6.7426174879074097e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:527., le:6.0702539980411530e-02 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:1.4079487609863281e+02,
                      le:1.0152873396873474e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.1126762390136719e+01,
                      le:9.3333333730697632e-01 }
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
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:2.4830769348144531e+02,
                      le:4.9023437500000000e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:78., le:6.6771723330020905e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
