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
                  - { var:4, quality:1.9348371582031250e+03,
                      le:7.4559617042541504e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:23, quality:5.0237481689453125e+02,
                      le:2.3236116976477206e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.6985406494140625e+02,
                      le:1.3907667994499207e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:5.0834588623046875e+02,
                      le:1.4459684491157532e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:4.0373348999023438e+02,
                      le:3.0487803742289543e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.4874185180664062e+02,
                      le:2.3774063587188721e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.1557186889648438e+02,
                      le:1.8018293380737305e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.8351492309570312e+02,
                      le:-6.6613376140594482e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:2.4158438110351562e+02,
                      le:4.0784847736358643e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.2447840881347656e+02,
                      le:5.7953166961669922e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:2.0056983947753906e+02,
                      le:2.4822562932968140e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.9973614501953125e+02,
                      le:6.2402522563934326e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:44., le:8.2669025287032127e-03 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 5.
               norm_class_idx: 5
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:78., le:3.4626182168722153e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:70, quality:1.1511764526367188e+02,
                      le:2.5298988912254572e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:34., le:6.3094541430473328e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:347., le:8.0536019802093506e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:3.9902035522460938e+02,
                      le:3.8811867125332355e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:31, quality:393., le:2.1036870311945677e-03 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:169, quality:1.2325000000000000e+02,
                      le:2.7407987508922815e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:8., le:6.3012588024139404e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5912730712890625e+03,
                      le:-6.6714680194854736e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.5880715332031250e+03,
                      le:7.8875664621591568e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:114, quality:1.5930012207031250e+03,
                      le:4.4802869670093060e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1588., le:4.1156131029129028e-01 }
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
               value: 1.
               norm_class_idx: 1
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
                  - { var:1, quality:1.8452667236328125e+03,
                      le:5.7489715516567230e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:6.2010095214843750e+02,
                      le:5.4630953818559647e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.7527880859375000e+02,
                      le:4.8747219145298004e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:334., le:3.1660929322242737e-02 }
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
                  - { var:54, quality:5.5240136718750000e+02,
                      le:6.0973930358886719e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.0209228515625000e+02,
                      le:6.0826689004898071e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.4579785156250000e+02,
                      le:3.7252795696258545e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:123., le:2.7463790774345398e-01 }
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
                  - { var:8, quality:4.7686145019531250e+02,
                      le:5.5241632461547852e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.6636363983154297e+01,
                      le:3.7616342306137085e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:11., le:4.1643537580966949e-02 }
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
                  - { var:11, quality:463., le:7.2366070747375488e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:77., le:4.6930447220802307e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:13, quality:1.7528572082519531e+02,
                      le:7.9311287403106689e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:121, quality:7., le:1.7971246270462871e-03 }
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
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:2.0107777099609375e+03,
                      le:3.1355826649814844e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.6858525390625000e+03,
                      le:1.4067668914794922e+00 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6779311523437500e+03,
                      le:1.0368262231349945e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:60, quality:1.6681706542968750e+03,
                      le:8.3626022387761623e-05 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.6733088378906250e+03,
                      le:5.6512117385864258e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1661., le:6.2254977226257324e-01 }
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
               splits:
                  - { var:45, quality:26., le:4.9434088170528412e-02 }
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
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:2.1285715103149414e+01,
                      le:1.1557177640497684e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:2.0941177368164062e+01,
                      le:1.9781516864895821e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:17., le:2.1686658263206482e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:72, quality:27., le:6.7791007459163666e-03 }
            -
               depth: 4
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
                  - { var:4, quality:1.9191960449218750e+03,
                      le:7.6227736473083496e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.8020190429687500e+02,
                      le:6.4833885431289673e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:6.3624481201171875e+02,
                      le:2.8948694467544556e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:399., le:8.0471014976501465e-01 }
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
                  - { var:4, quality:4.5693551635742188e+02,
                      le:3.7583911418914795e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:39, quality:1.7510169982910156e+02,
                      le:1.5634581446647644e-02 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:19, quality:177., le:2.5874268263578415e-02 }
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
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:3.5308786010742188e+02,
                      le:4.6141156926751137e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:3.7024391174316406e+01,
                      le:9.4619596004486084e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:3.7554054260253906e+01,
                      le:8.8639700412750244e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:3.5222221374511719e+01,
                      le:6.3980460166931152e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:9., le:6.1333966255187988e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:4., le:9.3566018342971802e-01 }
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
                  - { var:3, quality:9., le:8.2571446895599365e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:3.5087500000000000e+02,
                      le:3.7398189306259155e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:1.4666666984558105e+01,
                      le:1.3745704665780067e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:216, quality:3., le:1.9866319373250008e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:4.9983135986328125e+02,
                      le:9.8285349085927010e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:4.2899023437500000e+02,
                      le:2.3516483604907990e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.5202325439453125e+02,
                      le:7.7521932125091553e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.6280758666992188e+02,
                      le:4.9946751445531845e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:265., le:3.4872382879257202e-02 }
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
               splits:
                  - { var:10, quality:1.5312449645996094e+02,
                      le:6.5540993213653564e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:6.1909091949462891e+01,
                      le:1.7928287386894226e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:5.6612903594970703e+01,
                      le:1.4956363011151552e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:4.7655174255371094e+01,
                      le:6.4102566102519631e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.0592594146728516e+01,
                      le:6.7039310932159424e-02 }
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
                  - { var:39, quality:1.0693209838867188e+02,
                      le:1.7680635675787926e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.5214582824707031e+02,
                      le:5.3603243827819824e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:7.4913040161132812e+01,
                      le:6.5909773111343384e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:117, quality:4., le:2.0339740440249443e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:7.6104866027832031e+01,
                      le:9.9618661403656006e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:181, quality:3., le:2.1928396821022034e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:7.6047622680664062e+01,
                      le:5.0004345178604126e-01 }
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
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:23., le:3.1184896826744080e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:6.1153846740722656e+01,
                      le:7.3500680923461914e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:52., le:6.8109941482543945e-01 }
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
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1.5332996826171875e+03,
                      le:3.9184421300888062e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1543., le:1.0913500189781189e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:14., le:5.4934769868850708e-02 }
            -
               depth: 3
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
                  - { var:8, quality:1.3239310302734375e+03,
                      le:5.4583150148391724e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:3.6126528930664062e+02,
                      le:1.0018032480729744e-04 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.9405796051025391e+01,
                      le:1.5376984141767025e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.6198181152343750e+01,
                      le:5.4121136665344238e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:2.0117647171020508e+01,
                      le:1.9671943038702011e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:8., le:9.3906871974468231e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.5666666984558105e+01,
                      le:5.3759217262268066e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3., le:2.6919912546873093e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:27, quality:4.2142856597900391e+01,
                      le:1.3347022235393524e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:14., le:-5.6958878040313721e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:3.5025000000000000e+02,
                      le:5.1647536456584930e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:6.5000000000000000e+00,
                      le:4.5141607522964478e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:113, quality:4., le:1.0912698693573475e-02 }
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
                  - { var:2, quality:1.8848902587890625e+03,
                      le:5.2780240774154663e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.1931365966796875e+02,
                      le:3.6164864897727966e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.3875982666015625e+02,
                      le:2.9009349644184113e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:370., le:8.0304092168807983e-01 }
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
                  - { var:33, quality:4.7567672729492188e+02,
                      le:2.9579663276672363e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.4561749267578125e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.3503863525390625e+02,
                      le:5.3072935342788696e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:49, quality:4.8113769531250000e+02,
                      le:6.5530801657587290e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:4.8946472167968750e+02,
                      le:4.9670195579528809e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:4.5300665283203125e+02,
                      le:7.1428571827709675e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:2.9901004028320312e+02,
                      le:1.7398647964000702e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:199., le:4.8245567083358765e-01 }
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
                  - { var:14, quality:3.8813724517822266e+01,
                      le:8.8391351699829102e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:51., le:1.7608615756034851e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:111., le:3.9201471954584122e-02 }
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
                  - { var:54, quality:8.3144447326660156e+01,
                      le:1.5320512652397156e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.6666666030883789e+01,
                      le:1.2845118045806885e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:3., le:2.9583398252725601e-02 }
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
                  - { var:66, quality:6.8708862304687500e+01,
                      le:6.9735007127746940e-04 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:7.3184211730957031e+01,
                      le:9.6798725426197052e-03 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.2106666564941406e+01,
                      le:6.7600525915622711e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.3027023315429688e+01,
                      le:4.4027283787727356e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:62, quality:7.2028572082519531e+01,
                      le:6.2972289742901921e-04 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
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
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.6034405517578125e+03,
                      le:1.2135922588640824e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1605., le:2.8108865022659302e-01 }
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
                  - { var:4, quality:1.9585987548828125e+03,
                      le:7.5001311302185059e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:5.3815539550781250e+02,
                      le:8.8304560631513596e-03 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:7.8540863037109375e+02,
                      le:8.4600402042269707e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.4659436035156250e+02,
                      le:2.9042247682809830e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:375., le:7.1929603815078735e-01 }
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
                  - { var:2, quality:4.4191146850585938e+02,
                      le:4.1649326682090759e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:160, quality:3.5653598022460938e+02,
                      le:6.6050200257450342e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.5898498535156250e+02,
                      le:9.0751379728317261e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.7674035644531250e+02,
                      le:5.5204249918460846e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.6951678466796875e+02,
                      le:6.1675679683685303e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.7138409423828125e+02,
                      le:9.5885419845581055e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:350., le:7.9004192352294922e-01 }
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
                  - { var:7, quality:2.9125000000000000e+01,
                      le:1.0512499809265137e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:9.5714282989501953e+00,
                      le:9.9846273660659790e-01 }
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
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:1.4766658020019531e+02,
                      le:2.7613097429275513e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:4.6205127716064453e+01,
                      le:9.9800562858581543e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:39., le:8.8542294502258301e-01 }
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
                  - { var:16, quality:1.2134710693359375e+02,
                      le:8.8357758522033691e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.1392726898193359e+02,
                      le:7.2142851352691650e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:49, quality:1.0801851654052734e+02,
                      le:6.5530801657587290e-04 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:108., le:7.2658944129943848e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:9.3999996185302734e+00,
                      le:9.0106785297393799e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5., le:4.9905753135681152e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:32, quality:3.3871112060546875e+02,
                      le:3.2264450192451477e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:180., le:3.9850749075412750e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1.5732788085937500e+03,
                      le:3.9184421300888062e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.5810316162109375e+03,
                      le:2.1297185122966766e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.5710349121093750e+03,
                      le:1.0303687304258347e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1434., le:8.5853362083435059e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:17., le:5.8577442169189453e-01 }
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
                  - { var:9, quality:1.4595938720703125e+03,
                      le:9.3097782135009766e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:1.2091398925781250e+03,
                      le:9.6497023105621338e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.4904357910156250e+03,
                      le:6.1177248135209084e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.6166765136718750e+03,
                      le:3.7216224882286042e-05 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5776115722656250e+03,
                      le:9.5162510871887207e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.4887857666015625e+03,
                      le:7.0044219493865967e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.6083333969116211e+01,
                      le:6.1532467603683472e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:24., le:5.9391713142395020e-01 }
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
               splits:
                  - { var:16, quality:2.6428469848632812e+02,
                      le:7.1962678432464600e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:281., le:5.6568674743175507e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:2.7496868896484375e+02,
                      le:3.4362092614173889e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:157, quality:6.5736839294433594e+01,
                      le:3.3068782067857683e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.3333335876464844e+01,
                      le:4.7131635248661041e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:6., le:1.4274097047746181e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:2.5708001708984375e+02,
                      le:2.8374236077070236e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:233., le:7.0107400417327881e-01 }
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
                  - { var:9, quality:27., le:9.2084378004074097e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4.6531594848632812e+02,
                      le:7.3308765888214111e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:3.7781005859375000e+02,
                      le:9.8988115787506104e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.7502664184570312e+02,
                      le:6.2244546413421631e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.7253866577148438e+02,
                      le:4.0995903313159943e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:1.6990475463867188e+02,
                      le:9.8789107799530029e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.7039999389648438e+02,
                      le:6.5023314952850342e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.6898823547363281e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:170., le:6.2003534287214279e-02 }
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
                  - { var:1, quality:10., le:4.6849831938743591e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:6., le:5.7195770740509033e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.1280991363525391e+02,
                      le:8.8696235418319702e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.0892156982421875e+02,
                      le:3.4860378503799438e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:4.2196910858154297e+01,
                      le:9.5168352127075195e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:3.5181819915771484e+01,
                      le:9.5861470699310303e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:11., le:5.2727632224559784e-02 }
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
                  - { var:54, quality:14., le:5.4018920660018921e-01 }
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
                  - { var:7, quality:2.3469999694824219e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:2.3613389587402344e+02,
                      le:8.0791532993316650e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.3141558837890625e+02,
                      le:5.0399627536535263e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:6.9561401367187500e+01,
                      le:1.5076134586706758e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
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
                  - { var:13, quality:10., le:6.5833336114883423e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:69., le:1.8147837370634079e-02 }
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
               splits:
                  - { var:30, quality:2.0070434570312500e+02,
                      le:3.7946429103612900e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:8.1913848876953125e+01,
                      le:2.8571235015988350e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:6.1098361968994141e+01,
                      le:4.9030169844627380e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:60., le:5.1002657413482666e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:4.6533332824707031e+01,
                      le:1.0103269666433334e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:26, quality:15., le:2.9027576092630625e-03 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.4994632568359375e+03,
                      le:1.2078930158168077e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.3654208984375000e+03,
                      le:8.8502061367034912e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:1.3769781494140625e+03,
                      le:3.9154267869889736e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:132, quality:1.4422934570312500e+03,
                      le:1.2357601663097739e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.5470725097656250e+03,
                      le:5.5874812602996826e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.5267076416015625e+03,
                      le:4.5309528708457947e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.2708332061767578e+01,
                      le:9.2840975522994995e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.3636363983154297e+01,
                      le:6.2613636255264282e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:11., le:4.2007434368133545e-01 }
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
               splits:
                  - { var:37, quality:24., le:5.0057858228683472e-01 }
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
               splits:
                  - { var:22, quality:1.4941617431640625e+03,
                      le:7.2537353844381869e-05 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1460., le:1.0979485698044300e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:104., le:1.0491367429494858e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.3808332824707031e+02,
                      le:6.4996755123138428e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:1.3623529052734375e+02,
                      le:2.5476047769188881e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:136., le:2.8273787349462509e-02 }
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
                  - { var:5, quality:24., le:3.2167248427867889e-02 }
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
                  - { var:5, quality:2.4753730773925781e+02,
                      le:2.8784882277250290e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:134., le:4.2071938514709473e-02 }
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
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.2174667358398438e+02,
                      le:6.0081887245178223e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:2.6919909667968750e+02,
                      le:1.5430131461471319e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.5970092773437500e+02,
                      le:6.7469978332519531e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.9861956787109375e+02,
                      le:8.2747852802276611e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.1010447692871094e+02,
                      le:5.7137155532836914e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:85, quality:1.1905736541748047e+02,
                      le:1.1017838492989540e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:27, quality:1.2114633941650391e+02,
                      le:2.2123893722891808e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.1728816986083984e+02,
                      le:2.3593429476022720e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:30., le:4.6186000108718872e-02 }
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
                  - { var:33, quality:93., le:1.6588885337114334e-03 }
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
                  - { var:0, quality:7., le:7.4202075600624084e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.5152194213867188e+02,
                      le:6.0616992413997650e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.5918719482421875e+02,
                      le:4.7699175775051117e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:21., le:8.9055025577545166e-01 }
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
                  - { var:15, quality:348., le:3.3754739165306091e-01 }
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
                  - { var:4, quality:45., le:7.8583616018295288e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:9.7803741455078125e+01,
                      le:3.0681818723678589e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:9.6252044677734375e+01,
                      le:9.2443144321441650e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:8.7142858505249023e+00,
                      le:5.1258325576782227e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:5.5000000000000000e+00,
                      le:9.3721717596054077e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:4., le:7.1877157688140869e-01 }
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
                  - { var:14, quality:94., le:5.8324515819549561e-01 }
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
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:4.1650000000000000e+02,
                      le:5.6464451551437378e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:4., le:2.9591498896479607e-03 }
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
                  - { var:63, quality:1.3454803466796875e+03,
                      le:3.1543750083073974e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.8619824218750000e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.7762567138671875e+02,
                      le:1.1092437058687210e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:4.1975357055664062e+02,
                      le:1.0224948637187481e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:132, quality:3.7272857666015625e+02,
                      le:1.7406453844159842e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:3.1822122192382812e+02,
                      le:5.3500384092330933e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:180, quality:2.5421978759765625e+02,
                      le:1.9108280539512634e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.3830888366699219e+02,
                      le:1.8248175038024783e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:14., le:8.4309566020965576e-01 }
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
               splits:
                  - { var:38, quality:2.3302244567871094e+02,
                      le:4.8169592022895813e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:174., le:3.2937895506620407e-02 }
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
               splits:
                  - { var:0, quality:85., le:4.8502631485462189e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.2063157653808594e+02,
                      le:8.8674718141555786e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:95., le:2.7282607555389404e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:232., le:9.7370231151580811e-01 }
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:2.1448580932617188e+02,
                      le:1.5960584860295057e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:2.0858804321289062e+02,
                      le:3.4698998928070068e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:7.8263160705566406e+01,
                      le:5.1803816109895706e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:38., le:5.9831958264112473e-02 }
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
                  - { var:17, quality:1.3653398132324219e+02,
                      le:3.2256901264190674e-02 }
            -
               depth: 6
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
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.6433015136718750e+03,
                      le:5.6558236479759216e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:165, quality:1.7673626708984375e+02,
                      le:1.3850415125489235e-02 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:0, quality:1.7804571533203125e+02,
                      le:1.1584326624870300e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:175., le:1.0943627357482910e+00 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1770., le:4.8204532265663147e-01 }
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
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7462076416015625e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.1553118896484375e+02,
                      le:4.8753738403320312e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:376., le:3.2728645950555801e-02 }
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
                  - { var:19, quality:4.7255993652343750e+02,
                      le:1.0907588899135590e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:7.6048782348632812e+01,
                      le:8.7564587593078613e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:41., le:4.4945505261421204e-01 }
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
                  - { var:5, quality:5.3197906494140625e+02,
                      le:4.4598434120416641e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:378., le:1.4197531342506409e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:2.1125219726562500e+02,
                      le:2.5259619578719139e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:1.0683107757568359e+02,
                      le:6.3867336511611938e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.0151979827880859e+02,
                      le:5.8543622493743896e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4., le:3.8497257232666016e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:9.9105262756347656e+01,
                      le:5.1193512976169586e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:19., le:9.7086620330810547e-01 }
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
                  - { var:8, quality:1.7200000762939453e+01,
                      le:6.6862750053405762e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:10., le:4.1410052776336670e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.2313888549804688e+02,
                      le:6.2244546413421631e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:9.3042816162109375e+01,
                      le:1.2967051565647125e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:3.5222221374511719e+01,
                      le:3.6540770530700684e-01 }
            -
               depth: 8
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
               splits:
                  - { var:12, quality:6.1480690002441406e+01,
                      le:9.3273806571960449e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.7250000000000000e+01,
                      le:4.4004249572753906e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.5999999046325684e+00,
                      le:9.2762881517410278e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:5., le:4.0408886969089508e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.6578948974609375e+01,
                      le:6.4364314079284668e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:2.6722221374511719e+01,
                      le:8.5034011863172054e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.7470588684082031e+01,
                      le:6.2128233909606934e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.0258064270019531e+01,
                      le:1.2050788104534149e-01 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.2714286804199219e+01,
                      le:6.0703647136688232e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.2941177368164062e+01,
                      le:6.3153034448623657e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.0952381134033203e+01,
                      le:9.9935901165008545e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:3., le:9.9836552143096924e-01 }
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
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.8089553222656250e+03,
                      le:3.1355826649814844e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:168, quality:1.6605125732421875e+03,
                      le:1.1336515657603741e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.6982758789062500e+03,
                      le:5.5012309551239014e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:6, quality:1.1016471862792969e+02,
                      le:8.0644536018371582e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:116, quality:63., le:1.9841270986944437e-03 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:2, quality:53., le:7.7091313898563385e-02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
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
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:217, quality:1.2114189453125000e+03,
                      le:3.9154267869889736e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8230155029296875e+03,
                      le:5.5204249918460846e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.2072576904296875e+02,
                      le:2.8721770271658897e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.3616162109375000e+02,
                      le:2.5384668260812759e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:10., le:8.8473474979400635e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:448., le:8.2755558192729950e-02 }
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
                  - { var:24, quality:5.1820916748046875e+02,
                      le:4.8135593533515930e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.9335556030273438e+02,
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
                  - { var:48, quality:1.8690084838867188e+02,
                      le:8.3752092905342579e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.9043730163574219e+02,
                      le:6.3591271638870239e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.4077518463134766e+01,
                      le:9.0232372283935547e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.1400001525878906e+01,
                      le:8.2641255855560303e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:39, quality:4., le:1.7928287386894226e-02 }
            -
               depth: 10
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
               splits:
                  - { var:3, quality:33., le:8.3575093746185303e-01 }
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
                  - { var:4, quality:1.4468356323242188e+02,
                      le:6.7743539810180664e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:7.6941284179687500e+01,
                      le:9.5495271682739258e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:65., le:8.3174455165863037e-01 }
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
                  - { var:52, quality:3.1399999618530273e+01,
                      le:1.8310222029685974e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.3450000762939453e+01,
                      le:5.2388593554496765e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.3385280609130859e+01,
                      le:6.7078191041946411e-01 }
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
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.5718367004394531e+02,
                      le:4.2309466749429703e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:9.2818183898925781e+01,
                      le:6.7340064048767090e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.7717647552490234e+01,
                      le:7.6879394054412842e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:16., le:7.2222143411636353e-01 }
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
                  - { var:52, quality:5., le:1.6457903385162354e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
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
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:77, quality:1.4869846191406250e+03,
                      le:3.1355826649814844e-05 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8792285156250000e+03,
                      le:9.0235546231269836e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:54, quality:315., le:1.5560413897037506e-01 }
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
                  - { var:10, quality:1.3571693115234375e+03,
                      le:7.1836811304092407e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.4425146484375000e+02,
                      le:7.7136015892028809e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:49, quality:5.9640307617187500e+02,
                      le:3.1575622415402904e-05 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.3794958496093750e+02,
                      le:6.4396798610687256e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.3042333984375000e+02,
                      le:2.9154593124985695e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:316., le:1.3470587730407715e+00 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:6.0984615325927734e+01,
                      le:1.6351625919342041e+00 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:2.7392156600952148e+01,
                      le:1.9037136808037758e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:77, quality:2.1279069900512695e+01,
                      le:3.7252273614285514e-05 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.7951515197753906e+01,
                      le:1.0178570747375488e+00 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:7.5999999046325684e+00,
                      le:5.9739863872528076e-01 }
            -
               depth: 10
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:7, quality:5., le:8.0102038383483887e-01 }
            -
               depth: 11
               value: 5.
               norm_class_idx: 5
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.9666666030883789e+01,
                      le:4.9930360913276672e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.5461538314819336e+01,
                      le:8.8449943065643311e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:8.8500003814697266e+00,
                      le:8.9490389823913574e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:4.2097985839843750e+02,
                      le:8.9436960220336914e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.1210433959960938e+02,
                      le:5.9880596399307251e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:3.0405838012695312e+02,
                      le:2.9873925447463989e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.0498472595214844e+02,
                      le:3.2264664769172668e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.1049867248535156e+02,
                      le:5.9352792799472809e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.0462849426269531e+02,
                      le:3.9741823077201843e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:4.6043479919433594e+01,
                      le:1.1111111380159855e-03 }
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
                  - { var:52, quality:1.7144639587402344e+02,
                      le:9.5480166375637054e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:1.2605000305175781e+02,
                      le:1.4285714365541935e-02 }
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
                  - { var:3, quality:65., le:8.3972418308258057e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:12., le:1.1365129612386227e-02 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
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
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.4589492797851562e+02,
                      le:2.6062380522489548e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:1.3202984619140625e+02,
                      le:4.1138008236885071e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:66., le:5.9994339942932129e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:8.2545455932617188e+01,
                      le:1.2501393258571625e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:36., le:9.9847143888473511e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:18., le:4.9460601806640625e-01 }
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
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:2.2714285278320312e+02,
                      le:8.8826648890972137e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:4.1999998092651367e+00,
                      le:3.1047576665878296e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:4., le:1.7547585070133209e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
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
                  - { var:21, quality:2.9402703857421875e+02,
                      le:9.8547363281250000e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:2.9213113403320312e+02,
                      le:2.6385224191471934e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:61., le:5.9027135372161865e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.2439927978515625e+03,
                      le:9.7551557701081038e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.3212492675781250e+03,
                      le:9.8513185977935791e-01 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:31, quality:1.7645713806152344e+02,
                      le:1.9592477474361658e-03 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:24, quality:6.3279998779296875e+01,
                      le:4.9380803108215332e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:25., le:4.7102361917495728e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:1.2791953125000000e+03,
                      le:2.1075084805488586e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.2685097656250000e+03,
                      le:5.3672683238983154e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.2728427734375000e+03,
                      le:4.0970748662948608e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.3006428222656250e+03,
                      le:7.3929540812969208e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.3058822631835938e+01,
                      le:3.0187331140041351e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:1.4600000381469727e+01,
                      le:3.1578945927321911e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:5., le:1.0870370864868164e+00 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:3.4400001525878906e+01,
                      le:4.7835052013397217e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:2.8181818008422852e+01,
                      le:6.5413922071456909e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:11., le:4.4830452650785446e-02 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:18, quality:181., le:4.7181919217109680e-01 }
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
                  - { var:34, quality:1.3398383789062500e+03,
                      le:1.4061602763831615e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7935625000000000e+03,
                      le:6.8758882582187653e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:5.1954931640625000e+02,
                      le:4.9653297662734985e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:3.3087661743164062e+02,
                      le:1.1260504275560379e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:320., le:-5.3366613388061523e-01 }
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
                  - { var:18, quality:6.4785713195800781e+01,
                      le:3.9533147215843201e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:2.6200000762939453e+01,
                      le:8.8933432102203369e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:10., le:7.3121011257171631e-01 }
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
               splits:
                  - { var:22, quality:3.5580868530273438e+02,
                      le:1.2605042755603790e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:3.3993194580078125e+02,
                      le:9.9839282035827637e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.2178048706054688e+02,
                      le:-5.0664865970611572e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:41., le:3.0269894748926163e-02 }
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
                  - { var:13, quality:1.2587010955810547e+02,
                      le:6.3247764110565186e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:1.0007691955566406e+02,
                      le:6.5359479049220681e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8545454406738281e+02,
                      le:4.1311699897050858e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:1.0229357910156250e+02,
                      le:2.4745365604758263e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.0507476806640625e+02,
                      le:9.9936223030090332e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0566666412353516e+02,
                      le:1.0883871316909790e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:3., le:2.3369219154119492e-02 }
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
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:29, quality:1.7334461669921875e+03,
                      le:6.8200327455997467e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1699., le:6.0149421915411949e-04 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:65, quality:4.5038775634765625e+02,
                      le:1.4293882122728974e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.1424935913085938e+02,
                      le:9.8214286565780640e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:6.8615386962890625e+01,
                      le:-3.1796768307685852e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:52., le:8.9916691184043884e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:1.8836734008789062e+02,
                      le:6.0188539326190948e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:193., le:9.7204244136810303e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:132, quality:6.6666665077209473e+00,
                      le:8.4459461504593492e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3., le:5.9880241751670837e-03 }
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
                  - { var:34, quality:1.3382113037109375e+03,
                      le:1.3938345015048981e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:1.1520122070312500e+03,
                      le:3.3149066567420959e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:201, quality:1.0267282714843750e+03,
                      le:2.0251113164704293e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:9.7941876220703125e+02,
                      le:1.7186154145747423e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.0457655029296875e+03,
                      le:5.6643313169479370e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:4.1209637451171875e+02,
                      le:6.6212379932403564e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:1.8050578308105469e+02,
                      le:1.0410138405859470e-02 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:37, quality:71., le:4.9377804994583130e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.6281529235839844e+02,
                      le:3.2909896969795227e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.4920915222167969e+02,
                      le:6.3486254215240479e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.5139999389648438e+02,
                      le:7.1648073196411133e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:5., le:6.4104661345481873e-02 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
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
               splits:
                  - { var:0, quality:1.1762810058593750e+03,
                      le:7.2872146964073181e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.8506501770019531e+02,
                      le:9.5513653755187988e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.4719450378417969e+02,
                      le:2.5572668761014938e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:6.0828571319580078e+01,
                      le:3.9730790257453918e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:70., le:4.4266052544116974e-02 }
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
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:1.1204603576660156e+02,
                      le:6.2972289742901921e-04 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.2514286041259766e+02,
                      le:8.3097046613693237e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:14., le:3.1868513673543930e-02 }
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
                  - { var:10, quality:9.6666669845581055e+00,
                      le:6.0595238208770752e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:12., le:6.7811453342437744e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.9245986938476562e+01,
                      le:7.6399302482604980e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:5.5371429443359375e+01,
                      le:5.6579285860061646e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:5.1040000915527344e+01,
                      le:6.6927087306976318e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:4.5000000000000000e+00,
                      le:6.5000522136688232e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3., le:6.6764420270919800e-01 }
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
                  - { var:11, quality:4.8080001831054688e+01,
                      le:6.4944446086883545e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:25., le:4.7083191573619843e-02 }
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
                  - { var:8, quality:8.2222223281860352e+00,
                      le:6.0076630115509033e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:9., le:3.9645284414291382e-01 }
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
                  - { var:14, quality:3.2071430206298828e+01,
                      le:9.0104806423187256e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:28., le:6.2343752384185791e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:2.7608181762695312e+02,
                      le:3.8322556018829346e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:220., le:6.4313165843486786e-02 }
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
                  - { var:5, quality:5.0455136108398438e+02,
                      le:6.5495736896991730e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.8146929931640625e+02,
                      le:2.4078562855720520e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.3666667938232422e+01,
                      le:8.5357141494750977e-01 }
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
               splits:
                  - { var:1, quality:1.7060748291015625e+02,
                      le:4.4862531125545502e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.6988523864746094e+02,
                      le:9.0735417604446411e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:1.6830612182617188e+02,
                      le:8.7565672583878040e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:49., le:2.7865448594093323e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:31, quality:15., le:2.0093771163374186e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:228, quality:4.0312786865234375e+02,
                      le:4.7755491686984897e-04 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:66, quality:3.8231579589843750e+02,
                      le:3.1355826649814844e-05 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:6, quality:38., le:6.8729263544082642e-01 }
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
                  - { var:53, quality:1.4024036865234375e+03,
                      le:5.7596200704574585e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:27, quality:8.0545526123046875e+02,
                      le:3.3149066567420959e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:30, quality:6.3047680664062500e+02,
                      le:3.6019310355186462e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:8.4095562744140625e+02,
                      le:3.5345058422535658e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.3596350097656250e+02,
                      le:4.5443671941757202e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.6364804077148438e+02,
                      le:4.1311699897050858e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.4823596191406250e+02,
                      le:2.8382690623402596e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:116., le:7.5335776805877686e-01 }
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
                  - { var:11, quality:4.3430722045898438e+02,
                      le:6.6993641853332520e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:3.0535250854492188e+02,
                      le:4.9473682045936584e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:2.7216665649414062e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:1.0250000000000000e+01,
                      le:2.6862570084631443e-03 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:6.5000000000000000e+00,
                      le:5.1045864820480347e-02 }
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
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:31, quality:1.1670201873779297e+02,
                      le:4.7596383956260979e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.5043859863281250e+02,
                      le:8.8573402166366577e-01 }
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
                  - { var:52, quality:31., le:2.9778081178665161e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:4.6692816162109375e+02,
                      le:6.6146379709243774e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:3.7176077270507812e+02,
                      le:4.4633924961090088e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.5155287170410156e+02,
                      le:5.0486184656620026e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.2001754760742188e+02,
                      le:4.8566862940788269e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.1266666412353516e+02,
                      le:1.1190018057823181e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3., le:1.1828859150409698e-01 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:60, quality:4.7746833801269531e+01,
                      le:7.2780204936861992e-04 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.3666664123535156e+01,
                      le:6.1440162360668182e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.9666666030883789e+01,
                      le:5.0921368598937988e-01 }
            -
               depth: 11
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:6, quality:3., le:4.9977955222129822e-01 }
            -
               depth: 12
               value: 5.
               norm_class_idx: 5
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:2.9617459106445312e+02,
                      le:6.7743086814880371e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:48, quality:4.7878047943115234e+01,
                      le:6.2940584030002356e-05 }
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:41., le:3.4420859068632126e-02 }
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
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:420., le:6.9629842042922974e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:8.7873529052734375e+02,
                      le:6.8279510736465454e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:5.9428569793701172e+01,
                      le:3.7803024053573608e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:35., le:3.1376667320728302e-02 }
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
                  - { var:54, quality:1.2619245605468750e+03,
                      le:3.5612535430118442e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:7.2327935791015625e+02,
                      le:7.6333129405975342e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:28, quality:4.7270373535156250e+02,
                      le:8.8304560631513596e-03 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:117, quality:3.5715744018554688e+02,
                      le:1.3554217293858528e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:22, quality:3.3705294799804688e+02,
                      le:5.0493872165679932e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:340., le:5.0000000000000000e-01 }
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
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:38, quality:167., le:1.3061007857322693e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:9.1910131835937500e+02,
                      le:5.1269449293613434e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:4.2212857055664062e+02,
                      le:3.1145732849836349e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:2.9325888061523438e+02,
                      le:9.9825483560562134e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:390., le:6.3083016872406006e-01 }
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
                  - { var:34, quality:73., le:1.2730835378170013e-01 }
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
                  - { var:112, quality:2.1681817626953125e+02,
                      le:2.1109428256750107e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:2.2703773498535156e+02,
                      le:6.7275577783584595e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:2.0821052551269531e+02,
                      le:1.7911876738071442e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:3.5599998474121094e+01,
                      le:4.5579218864440918e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:5., le:1.9301848113536835e-01 }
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
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:6.7143670654296875e+02,
                      le:6.4736986160278320e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:76., le:8.4856897592544556e-04 }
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
               splits:
                  - { var:61, quality:638., le:3.7648614495992661e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.2349602050781250e+03,
                      le:4.5855198055505753e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.0300842285156250e+03,
                      le:1.2104369699954987e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:5.9233331298828125e+02,
                      le:6.4904642105102539e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:6., le:5.6152170896530151e-01 }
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
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:1.3157947998046875e+03,
                      le:5.6103157997131348e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:65, quality:7.6234613037109375e+02,
                      le:5.9129612054675817e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:117, quality:5.3157934570312500e+02,
                      le:3.4362092614173889e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:5.4083276367187500e+02,
                      le:8.7554466724395752e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:4.1449224853515625e+02,
                      le:1.9592477474361658e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:2.5329759216308594e+02,
                      le:6.5011052356567234e-05 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.8280645751953125e+02,
                      le:6.4416334033012390e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:31., le:1.2083184719085693e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:26., le:8.1395350396633148e-02 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:4.4355191040039062e+02,
                      le:6.6784135997295380e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:8.6695655822753906e+01,
                      le:4.7479931265115738e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:4.2181819915771484e+01,
                      le:3.7174720782786608e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.0339767456054688e+01,
                      le:4.8834420740604401e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:7., le:9.1905927658081055e-01 }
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
                  - { var:9, quality:37., le:8.9270102977752686e-01 }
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
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:400., le:6.9814592599868774e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:2.5312458801269531e+02,
                      le:6.8313956260681152e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.9711697387695312e+02,
                      le:2.7374720200896263e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:264., le:7.3020082712173462e-01 }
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
                  - { var:18, quality:41., le:3.9943510293960571e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:4.2605593872070312e+02,
                      le:5.2033203840255737e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:4.2567135620117188e+02,
                      le:4.2272931896150112e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:3., le:1.6698704566806555e-03 }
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
               splits:
                  - { var:34, quality:4.2404348754882812e+02,
                      le:8.1361364573240280e-03 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:113, quality:46., le:1.0121457744389772e-03 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:9., le:6.4775276184082031e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:9.6374279785156250e+02,
                      le:5.7550026103854179e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:3.3557797241210938e+02,
                      le:5.4880380630493164e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:3.1462512207031250e+02,
                      le:9.4093602895736694e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:86, quality:5.0071430206298828e+01,
                      le:4.2528431862592697e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:2.3125000000000000e+01,
                      le:3.5882157087326050e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:1.4142857551574707e+01,
                      le:1.3978251814842224e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:69, quality:14., le:2.4056969583034515e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:22, quality:28., le:1.2538225948810577e-01 }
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
                  - { var:3, quality:9.1197930908203125e+02,
                      le:9.2118597030639648e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.2774731445312500e+02,
                      le:5.8422255516052246e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:2.0590521240234375e+02,
                      le:1.5211724676191807e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:70, quality:1.6534556579589844e+02,
                      le:1.2532411143183708e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.7908030700683594e+02,
                      le:9.5062887668609619e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:8.4510070800781250e+01,
                      le:6.3856958877295256e-04 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:7.9854904174804688e+01,
                      le:9.0434312820434570e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:9.2450630187988281e+01,
                      le:4.9478694796562195e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.6457141876220703e+01,
                      le:8.2354599237442017e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:5., le:3.1827852129936218e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.3222221374511719e+01,
                      le:3.6769649386405945e-01 }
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
                  - { var:5, quality:79., le:4.5141559094190598e-02 }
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
               splits:
                  - { var:10, quality:2.4719999313354492e+01,
                      le:6.7384290695190430e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:21., le:7.1852135658264160e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:9., le:3.2733440399169922e-01 }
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
               splits:
                  - { var:2, quality:1.5358761596679688e+02,
                      le:4.1848409920930862e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.1254364013671875e+02,
                      le:4.6585321426391602e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.6080810546875000e+01,
                      le:9.7748917341232300e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:99., le:7.4597334861755371e-01 }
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
               splits:
                  - { var:15, quality:22., le:2.9910221695899963e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:45., le:8.8669478893280029e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:44., le:1.1820301413536072e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:734., le:1.6275081038475037e-01 }
            -
               depth: 4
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
                  - { var:24, quality:1.3295136718750000e+03,
                      le:1.9508389232214540e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.5743476562500000e+03,
                      le:1.0018032480729744e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8348751220703125e+03,
                      le:4.9225434660911560e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:3.4251101684570312e+02,
                      le:1.4372323639690876e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:2.3978555297851562e+02,
                      le:3.0487803742289543e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:173, quality:2.0186848449707031e+02,
                      le:1.9592476019170135e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:2.1084655761718750e+02,
                      le:1.2538225948810577e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:2.0768226623535156e+02,
                      le:1.2959000468254089e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.3014482116699219e+02,
                      le:6.7480158805847168e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.0296966552734375e+01,
                      le:6.3079786300659180e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.7268505096435547e+01,
                      le:1.0854241847991943e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:53., le:5.0317108631134033e-01 }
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
                  - { var:3, quality:1.1399999618530273e+01,
                      le:8.5969555377960205e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3725862121582031e+02,
                      le:4.7247692942619324e-02 }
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
                  - { var:11, quality:1.0026595306396484e+02,
                      le:6.2609052658081055e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:85., le:1.2039043009281158e-01 }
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
                  - { var:0, quality:33., le:6.1272948980331421e-02 }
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
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.9966667175292969e+02,
                      le:2.7827885746955872e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:168, quality:12., le:2.5841817259788513e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:63, quality:1.6620050048828125e+03,
                      le:1.7831753939390182e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.6051600341796875e+03,
                      le:7.3684021830558777e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:49, quality:4.6258064270019531e+01,
                      le:2.3651844821870327e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:31., le:7.0654802024364471e-02 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:136, quality:3.7300772094726562e+02,
                      le:7.8033556928858161e-04 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:3.0924038696289062e+02,
                      le:8.1782102584838867e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:84., le:4.8798315227031708e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.3589526367187500e+02,
                      le:4.9105286598205566e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:2.5419010925292969e+02,
                      le:9.9601596593856812e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:263., le:1.4309337735176086e-01 }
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
               splits:
                  - { var:24, quality:1.0681333160400391e+02,
                      le:5.5998504161834717e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:173, quality:20., le:1.9638649246189743e-04 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.0265367889404297e+02,
                      le:9.4060850143432617e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:112, quality:6.3599998474121094e+01,
                      le:1.3661201810464263e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:5., le:8.3791213110089302e-03 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:5.0777778625488281e+01,
                      le:1.8362533301115036e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:6.8285713195800781e+01,
                      le:5.7926583290100098e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:28., le:3.8654321432113647e-01 }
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
                  - { var:9, quality:1.4502733154296875e+03,
                      le:9.3097782135009766e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.6034294433593750e+03,
                      le:1.2055446859449148e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7584396972656250e+03,
                      le:7.4201065301895142e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:3.3649850463867188e+02,
                      le:8.0614906549453735e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.3235134887695312e+02,
                      le:1.0297806560993195e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:32, quality:37., le:3.2535162568092346e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.1234967041015625e+02,
                      le:6.6022402048110962e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:3.5223422241210938e+02,
                      le:4.9666941165924072e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.1679998779296875e+02,
                      le:5.0551548600196838e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:3., le:9.9902534484863281e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4., le:6.8800479173660278e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:39., le:1.0370370149612427e+00 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:8., le:9.1621971130371094e-01 }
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
                  - { var:6, quality:4.9729999542236328e+01,
                      le:7.5064098834991455e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.6801471710205078e+01,
                      le:6.0415256023406982e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:1.0461538314819336e+01,
                      le:1.5113350003957748e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:13., le:5.1205068826675415e-02 }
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
                  - { var:2, quality:3.2060607910156250e+01,
                      le:3.1037092208862305e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.1333333969116211e+01,
                      le:4.5863759517669678e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:6., le:5.8248150348663330e-01 }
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
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:3.5500000000000000e+01,
                      le:3.9158877730369568e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:55, quality:8.7272729873657227e+00,
                      le:5.8365757577121258e-03 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:11., le:9.5769226551055908e-01 }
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
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1533., le:5.9285208582878113e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:3.4000592041015625e+02,
                      le:4.7658875584602356e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:11, quality:3.3616665649414062e+02,
                      le:4.7337383031845093e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:1.0500000000000000e+01,
                      le:8.4334291517734528e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:4., le:2.7566370368003845e-01 }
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
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:30, quality:5.0067065429687500e+02,
                      le:3.7946429103612900e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.7313055419921875e+02,
                      le:3.5901927947998047e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.2850231933593750e+02,
                      le:7.6568353176116943e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:70, quality:3.7395800781250000e+02,
                      le:1.2500000000000000e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4.0703909301757812e+02,
                      le:1.0051542520523071e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:27., le:7.7351495623588562e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.4675762939453125e+02,
                      le:4.5763786882162094e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.9067395019531250e+02,
                      le:6.2018519639968872e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:27., le:1.0355029255151749e-01 }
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
                  - { var:12, quality:2.7333334350585938e+02,
                      le:9.1458332538604736e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:6., le:4.9575370550155640e-01 }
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
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:31, quality:1.6051132202148438e+02,
                      le:1.5288887079805136e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.7718113708496094e+02,
                      le:9.9847245216369629e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:7.3181816101074219e+01,
                      le:8.4387683868408203e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:11., le:9.9034234881401062e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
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
                  - { var:9, quality:1.3588737792968750e+03,
                      le:9.3088519573211670e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.7575620117187500e+03,
                      le:7.4418473243713379e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:6.3534051513671875e+02,
                      le:5.7349286973476410e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:2.8696694946289062e+02,
                      le:5.6115806102752686e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:2.9146667480468750e+02,
                      le:3.7280701100826263e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:2.2112539672851562e+02,
                      le:2.6796637102961540e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:114, quality:4.7666667938232422e+01,
                      le:2.3757405579090118e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:9.4461536407470703e+00,
                      le:1.3272047042846680e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:2.0564311218261719e+02,
                      le:1.1135857785120606e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:2.8403448486328125e+02,
                      le:3.3625565469264984e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:58., le:4.5339626073837280e-01 }
            -
               depth: 9
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.9083333969116211e+01,
                      le:2.7367727831006050e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:60, quality:1.7523809432983398e+01,
                      le:1.8129078671336174e-04 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.9500000000000000e+01,
                      le:4.5184679329395294e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:62, quality:4., le:6.2972289742901921e-04 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:9, quality:3., le:7.3358792066574097e-01 }
            -
               depth: 10
               value: 5.
               norm_class_idx: 5
            -
               depth: 10
               value: 3.
               norm_class_idx: 3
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
                  - { var:34, quality:4.7204327392578125e+02,
                      le:3.5668192431330681e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:69, quality:416., le:2.8636885690502822e-04 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.4591885986328125e+03,
                      le:9.4746410846710205e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1457., le:5.9221338480710983e-02 }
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
               splits:
                  - { var:45, quality:1.0666666984558105e+01,
                      le:7.8875664621591568e-04 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:201, quality:4.8944592285156250e+02,
                      le:2.0251113164704293e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.7870223999023438e+02,
                      le:9.2102277278900146e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:53, quality:6.9877189636230469e+01,
                      le:5.1039206981658936e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:7.2099998474121094e+01,
                      le:9.3941735103726387e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:6.0087272644042969e+01,
                      le:1.8546845018863678e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:1.4473684310913086e+01,
                      le:4.6081119775772095e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:1.1666666984558105e+01,
                      le:4.8940679430961609e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:5.0909090042114258e+00,
                      le:9.9964106082916260e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:7.7333331108093262e+00,
                      le:9.1639387607574463e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:36, quality:6., le:4.6904243528842926e-02 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:5., le:8.5442751646041870e-02 }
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
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:4.9947368621826172e+01,
                      le:5.1202023029327393e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:19., le:4.9402050673961639e-02 }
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
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.7940390014648438e+02,
                      le:7.5896394252777100e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:3.6960150146484375e+02,
                      le:2.5307245552539825e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.2362827301025391e+02,
                      le:1.3924416899681091e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.6669812011718750e+02,
                      le:4.6483650803565979e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:106., le:6.0544155538082123e-02 }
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
                  - { var:15, quality:2.6435073852539062e+02,
                      le:-5.3736805915832520e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.8818873596191406e+02,
                      le:9.9846953153610229e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.1473504638671875e+02,
                      le:-5.0761097669601440e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:3., le:4.9806946516036987e-01 }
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
               splits:
                  - { var:24, quality:1.1316666412353516e+02,
                      le:4.8741006851196289e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:48., le:6.1338640749454498e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:49, quality:7.9438354492187500e+01,
                      le:6.5530801657587290e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:9.1754524230957031e+01,
                      le:9.5861470699310303e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:8.9602149963378906e+01,
                      le:5.3559029102325439e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.6125000000000000e+01,
                      le:4.2394459247589111e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:1.3142857551574707e+01,
                      le:1.3269661366939545e-01 }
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
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:37., le:6.1325781047344208e-02 }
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
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:2.9066667556762695e+01,
                      le:4.5143312215805054e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:30., le:8.3604335784912109e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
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
                  - { var:34, quality:1.3448109130859375e+03,
                      le:1.3938345015048981e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.8560247802734375e+03,
                      le:5.0947058945894241e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5.5526416015625000e+02,
                      le:9.2263543605804443e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:300., le:3.3561792969703674e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.9058822631835938e+01,
                      le:7.1033966541290283e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5181818008422852e+01,
                      le:8.2821094989776611e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:11., le:7.0701748132705688e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:4.9058532714843750e+02,
                      le:6.6380724310874939e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.8629968261718750e+02,
                      le:4.4603019952774048e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:269., le:2.9982097446918488e-02 }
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
                  - { var:2, quality:2.4589163208007812e+02,
                      le:4.1188627481460571e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.8531497192382812e+02,
                      le:1.1176922321319580e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:1.4547561645507812e+02,
                      le:7.6481834985315800e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.4879502868652344e+02,
                      le:3.7715855985879898e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:1.4761250305175781e+02,
                      le:5.5165410041809082e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.4898513793945312e+02,
                      le:9.1650438308715820e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:3., le:3.1304419040679932e-02 }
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
               splits:
                  - { var:12, quality:4.3379844665527344e+01,
                      le:9.1793590784072876e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:10, quality:43., le:6.7826354503631592e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:4.6666665077209473e+00,
                      le:5.2884317934513092e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3., le:9.9903476238250732e-01 }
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
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.3111625671386719e+02,
                      le:7.0956152677536011e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.5500000000000000e+01,
                      le:3.4647119045257568e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:1.0199999809265137e+01,
                      le:6.9256269931793213e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1667., le:5.6149578094482422e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:9, quality:3.1782891845703125e+02,
                      le:9.1567462682723999e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:4.2523312377929688e+02,
                      le:2.3493039608001709e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:123., le:6.4721107482910156e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.1733333587646484e+02,
                      le:6.0497939586639404e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:24., le:3.7679601460695267e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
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
                  - { var:10, quality:8.4542869567871094e+01,
                      le:7.1080589294433594e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:73., le:9.1892623901367188e-01 }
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
                  - { var:38, quality:2.5333333969116211e+01,
                      le:5.8569145202636719e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:200, quality:6., le:2.5807648897171021e-02 }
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
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.8146195068359375e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:5.4518347167968750e+02,
                      le:2.2989962249994278e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.1149502563476562e+02,
                      le:7.6614302396774292e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:5.6225323486328125e+02,
                      le:-5.3401756286621094e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:387., le:8.0509811639785767e-01 }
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
                  - { var:38, quality:2.5467581176757812e+02,
                      le:6.1120045185089111e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:2.1374649047851562e+02,
                      le:3.2613122463226318e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.6666666030883789e+01,
                      le:6.3595962524414062e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:3., le:6.0571753978729248e-01 }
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
                  - { var:33, quality:199., le:1.6002045013010502e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.3949957275390625e+02,
                      le:8.2933616638183594e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:4.3653060913085938e+01,
                      le:1.5190739184617996e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:49., le:4.4456299394369125e-02 }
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
                  - { var:13, quality:1.9915383911132812e+02,
                      le:6.6066014766693115e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.1306896209716797e+02,
                      le:1.1882697045803070e-01 }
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
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:184., le:4.6622086316347122e-02 }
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
                  - { var:185, quality:1.6147379150390625e+03,
                      le:2.5252525229007006e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.9381090087890625e+03,
                      le:1.0092975571751595e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6196437988281250e+03,
                      le:5.9744727611541748e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:105., le:6.6822063922882080e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.5950952148437500e+03,
                      le:1.6760298609733582e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:52, quality:21., le:7.4758134782314301e-02 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:31, quality:3.6819363403320312e+02,
                      le:5.6924467207863927e-04 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:377., le:5.6577948853373528e-03 }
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
                  - { var:7, quality:1.8266671142578125e+03,
                      le:9.1293048858642578e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.7490364990234375e+03,
                      le:1.2097889557480812e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.5924602050781250e+03,
                      le:8.6951589584350586e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:52, quality:1.5778117675781250e+03,
                      le:8.7824389338493347e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:8.7973065185546875e+02,
                      le:2.3119837045669556e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:8.7609741210937500e+02,
                      le:6.2685608863830566e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:8.8128570556640625e+02,
                      le:6.4790472388267517e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:7., le:2.8410531580448151e-02 }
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
               depth: 6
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
                  - { var:36, quality:24., le:1.6928933560848236e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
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
                  - { var:2, quality:7.8424688720703125e+02,
                      le:2.8761686757206917e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:4.1101995849609375e+02,
                      le:9.6968775987625122e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:401., le:2.5057254359126091e-02 }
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
                  - { var:2, quality:7.0543066406250000e+02,
                      le:4.0369357913732529e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.5352850341796875e+02,
                      le:9.7173190116882324e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.5581652832031250e+02,
                      le:7.3980975151062012e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5.6508789062500000e+02,
                      le:6.5081045031547546e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.5943475341796875e+02,
                      le:9.9840390682220459e-01 }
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
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:27, quality:4., le:8.3774968981742859e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:9, quality:3.2393746948242188e+02,
                      le:9.0594518184661865e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:45, quality:2.0346153259277344e+02,
                      le:4.2045072768814862e-04 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:13., le:1.5617853403091431e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:4, quality:2.8112222290039062e+02,
                      le:4.8128202557563782e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.7410072326660156e+02,
                      le:6.0384884476661682e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.3505796813964844e+02,
                      le:3.9996099472045898e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:138., le:9.1194856166839600e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:185, quality:1.2892648925781250e+03,
                      le:2.2550225257873535e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8766677246093750e+03,
                      le:9.1293048858642578e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.9183090820312500e+03,
                      le:8.3450561761856079e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:262., le:5.0911041907966137e-03 }
            -
               depth: 4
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
                  - { var:0, quality:1689., le:6.2809094786643982e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.7091564941406250e+02,
                      le:6.2950980663299561e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:7.0408459472656250e+02,
                      le:6.0891658067703247e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:69, quality:543., le:2.1453754603862762e-01 }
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
               splits:
                  - { var:14, quality:3.0961990356445312e+02,
                      le:8.8181895017623901e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:221., le:8.6722508072853088e-02 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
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
                  - { var:2, quality:1.7903916015625000e+03,
                      le:5.0007101148366928e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:201, quality:6.3027795410156250e+02,
                      le:2.0251113164704293e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.0440454101562500e+02,
                      le:4.8520330339670181e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:165, quality:3.4605157470703125e+02,
                      le:1.1727078817784786e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:62, quality:3.4306405639648438e+02,
                      le:8.2644628128036857e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:2.7900717163085938e+02,
                      le:3.1660929322242737e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:279., le:1.7720588445663452e+00 }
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.8986074829101562e+02,
                      le:5.7633823156356812e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:5.2665222167968750e+02,
                      le:1.0892857313156128e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.8341278076171875e+02,
                      le:3.6404481530189514e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.7602729797363281e+01,
                      le:6.3148146867752075e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.3797870635986328e+01,
                      le:2.6435154676437378e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:4.5666667938232422e+01,
                      le:4.7464877367019653e-01 }
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:8, quality:3., le:2.4763178825378418e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:4., le:8.6666667461395264e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:1.9888889312744141e+01,
                      le:5.5586349964141846e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:9., le:1.0703704357147217e+00 }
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
                  - { var:15, quality:4.5220413208007812e+02,
                      le:-6.6457867622375488e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:2.9051162719726562e+02,
                      le:1.4285714365541935e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.6601133728027344e+02,
                      le:6.0069882869720459e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:5., le:1.5192744135856628e-01 }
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
                  - { var:15, quality:1.6627130126953125e+02,
                      le:4.0268681943416595e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.5675325012207031e+02,
                      le:8.2189989089965820e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.3708888244628906e+02,
                      le:3.2964050769805908e-01 }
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
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:135., le:7.5795209407806396e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:116, quality:6.5785713195800781e+01,
                      le:2.5839793961495161e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:6.6880950927734375e+01,
                      le:8.8621294498443604e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.2399999618530273e+01,
                      le:4.6398919820785522e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:5., le:1.6415093839168549e-01 }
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
                  - { var:18, quality:6.7666664123535156e+01,
                      le:5.7162070274353027e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:6.6947364807128906e+01,
                      le:6.2645757198333740e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:70., le:1.1094164848327637e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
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
               splits:
                  - { var:86, quality:6., le:7.9754598438739777e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.3600000381469727e+01,
                      le:6.1468255519866943e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5., le:4.3004155158996582e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:3.8071430206298828e+01,
                      le:1.6949152341112494e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:28., le:2.5772031396627426e-02 }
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
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:1.9227584228515625e+03,
                      le:3.1355826649814844e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.6300656738281250e+03,
                      le:2.8484617359936237e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:45, quality:1.6680109863281250e+03,
                      le:6.3445223495364189e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:132, quality:1.6306678466796875e+03,
                      le:1.8037518020719290e-04 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:30, quality:1631., le:3.6019310355186462e-02 }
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
               splits:
                  - { var:30, quality:3., le:3.4090906381607056e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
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
                  - { var:15, quality:1.4815388183593750e+03,
                      le:6.6123485565185547e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6390427246093750e+03,
                      le:8.8546085357666016e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:29, quality:5.2599676513671875e+02,
                      le:6.6380724310874939e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:7.3411523437500000e+02,
                      le:1.5130853652954102e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:4.4077435302734375e+02,
                      le:5.8409678936004639e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.3026251220703125e+02,
                      le:5.3338527679443359e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.0802111816406250e+02,
                      le:7.4113249778747559e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.4194158935546875e+02,
                      le:4.1656896471977234e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.9367294311523438e+02,
                      le:5.0374937057495117e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:4.0114797973632812e+02,
                      le:6.2966489791870117e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:3.8900839233398438e+02,
                      le:4.7417357563972473e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:238., le:8.6450101807713509e-03 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:14., le:6.5099203586578369e-01 }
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
               splits:
                  - { var:36, quality:26., le:1.7583252489566803e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:5.5115383148193359e+01,
                      le:5.9893089532852173e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:4.5523811340332031e+01,
                      le:7.4605947732925415e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:34, quality:21., le:1.9872814300470054e-04 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:8.6025642395019531e+01,
                      le:4.4723531603813171e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:7.6052635192871094e+01,
                      le:2.2522574663162231e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:38., le:6.8999272584915161e-01 }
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
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:39, quality:1.0868140411376953e+02,
                      le:5.4178698919713497e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:1.2215879821777344e+02,
                      le:8.3411514759063721e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:9.6830299377441406e+01,
                      le:2.0471068099141121e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3., le:6.8627190589904785e-01 }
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
                  - { var:10, quality:1.0230188751220703e+02,
                      le:7.1477401256561279e-01 }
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
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:34., le:2.6692228391766548e-02 }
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
                  - { var:4, quality:1.4928085937500000e+03,
                      le:7.6958787441253662e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.2478186035156250e+02,
                      le:9.0513539314270020e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:6.9166664123535156e+01,
                      le:9.5256179571151733e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.4142856597900391e+01,
                      le:3.0531629920005798e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:14., le:1.0153321176767349e-01 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:92., le:2.1054954826831818e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.4320013427734375e+03,
                      le:6.4412903785705566e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1432., le:9.6413445472717285e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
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
                  - { var:2, quality:1.7748259277343750e+03,
                      le:5.0820227712392807e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.2325665283203125e+02,
                      le:2.8761686757206917e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4.5904028320312500e+02,
                      le:3.4660607576370239e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:447., le:9.5293365418910980e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.3823510742187500e+02,
                      le:4.0367595851421356e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.0440209960937500e+02,
                      le:5.2866780757904053e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.6701708984375000e+02,
                      le:5.5204249918460846e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.6404937744140625e+02,
                      le:3.5052798688411713e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:1.5832000732421875e+02,
                      le:9.6062743663787842e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.1727272033691406e+01,
                      le:1.4864185452461243e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:11., le:7.9988777637481689e-01 }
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
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:5.2571430206298828e+01,
                      le:6.3793456554412842e-01 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:201, quality:2.7127166748046875e+02,
                      le:2.0251113164704293e-04 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.3194760131835938e+02,
                      le:4.9583885073661804e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:3.3945453643798828e+01,
                      le:4.4234234094619751e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:3.8135135650634766e+01,
                      le:4.0840393304824829e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:2.7899999618530273e+01,
                      le:4.2488209903240204e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.5125000000000000e+01,
                      le:1.2030988931655884e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:16., le:6.1023809015750885e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:183, quality:1.0807207489013672e+02,
                      le:8.2978725433349609e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:111., le:8.8406038284301758e-01 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:62, quality:1.9424766845703125e+03,
                      le:7.3948089266195893e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:56, quality:1.5699176025390625e+03,
                      le:3.1470292015001178e-05 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.5924223632812500e+03,
                      le:1.6816607117652893e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1579., le:1.0068135708570480e-01 }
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
               splits:
                  - { var:1, quality:19., le:1.0806405544281006e-01 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:32, quality:15., le:4.2080074548721313e-01 }
            -
               depth: 4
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
               splits:
                  - { var:21, quality:4.5206250000000000e+02,
                      le:2.6501342654228210e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:205, quality:32., le:2.3148147389292717e-02 }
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:1.2993426513671875e+03,
                      le:6.5809383988380432e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.6422403564453125e+03,
                      le:6.5837204456329346e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:655., le:2.3893138766288757e-01 }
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
               splits:
                  - { var:27, quality:1.3171579589843750e+03,
                      le:4.4175628572702408e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.4524803466796875e+03,
                      le:4.5987777411937714e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:27, quality:3.7721997070312500e+02,
                      le:1.0330578079447150e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.0698452758789062e+02,
                      le:6.2896102666854858e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:2.3731784057617188e+02,
                      le:4.5255895704030991e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:9.6178215026855469e+01,
                      le:4.4324014335870743e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:101., le:9.2837941646575928e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:286., le:6.0525082051753998e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:4.8903125000000000e+02,
                      le:9.9967837333679199e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:2.5206779479980469e+02,
                      le:6.5348553657531738e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.1422222137451172e+02,
                      le:7.7577096223831177e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:36., le:8.7010085582733154e-01 }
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
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.1080648803710938e+02,
                      le:2.8374236077070236e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:306., le:4.7440901398658752e-01 }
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
                  - { var:0, quality:128., le:4.4249411672353745e-02 }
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
                  - { var:12, quality:1.3364132080078125e+03,
                      le:9.4217592477798462e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.4473437500000000e+03,
                      le:7.3966477066278458e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.3630648193359375e+03,
                      le:7.3737576603889465e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:201, quality:172., le:2.0424836839083582e-04 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.3188740234375000e+03,
                      le:9.3700397014617920e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:1.3324907226562500e+03,
                      le:1.4462005347013474e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.3703752441406250e+03,
                      le:1.3172288890928030e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:86, quality:1.4342528076171875e+03,
                      le:2.4096127599477768e-03 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.4597272949218750e+03,
                      le:5.6073736399412155e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:24, quality:7.3297294616699219e+01,
                      le:4.9508839845657349e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:30., le:8.8832867145538330e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:2.8266666412353516e+01,
                      le:7.5290250778198242e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:183, quality:2.6307691574096680e+01,
                      le:3.3333334140479565e-03 }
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
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:69, quality:1.7027272033691406e+02,
                      le:1.7449682578444481e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:69, quality:88., le:2.5596788525581360e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:6.9115386962890625e+01,
                      le:2.2352612577378750e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.0468961334228516e+02,
                      le:6.0974191874265671e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:102., le:3.5655477643013000e-01 }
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
               splits:
                  - { var:15, quality:5.0771930694580078e+01,
                      le:3.2516539096832275e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:5.5095237731933594e+01,
                      le:6.0689546167850494e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:21., le:7.4767595529556274e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:3.5181819915771484e+01,
                      le:6.8304848670959473e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:18, quality:11., le:4.8754417896270752e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:4.9550524902343750e+02,
                      le:1.4151462912559509e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:117, quality:413., le:6.1177248135209084e-03 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:1.7778074645996094e+02,
                      le:2.6727404445409775e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7051802062988281e+02,
                      le:2.8295664116740227e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:111., le:2.5022383779287338e-02 }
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
                  - { var:114, quality:7.4250000000000000e+01,
                      le:1.8248175038024783e-03 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:32, quality:8., le:4.0575397014617920e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:3.2005410766601562e+02,
                      le:6.1091363430023193e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.4262384033203125e+02,
                      le:5.5022757500410080e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:3.4460775756835938e+02,
                      le:6.7230284214019775e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:3.2904574584960938e+02,
                      le:9.9846512079238892e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:122., le:2.9978841543197632e-02 }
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
                  - { var:20, quality:2.2990979003906250e+02,
                      le:9.9847209453582764e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:1.2816667175292969e+02,
                      le:1.5245813131332397e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:12., le:1.7582330107688904e-01 }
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
                  - { var:21, quality:1.1156208801269531e+02,
                      le:6.4102566102519631e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.1716783142089844e+02,
                      le:1.2127173691987991e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:1.2269338226318359e+02,
                      le:9.0427434444427490e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:12., le:1.6320656239986420e-01 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:137, quality:55., le:4.0816326509229839e-04 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:40., le:5.6215137243270874e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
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
                  - { var:5, quality:1.8323895263671875e+03,
                      le:5.6769371032714844e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.7374029541015625e+02,
                      le:6.3072955608367920e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.4035601806640625e+02,
                      le:7.2960066795349121e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:4.6930224609375000e+02,
                      le:1.7762098461389542e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.7563076782226562e+02,
                      le:3.8909214735031128e-01 }
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:20, quality:5., le:1.6739446669816971e-02 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8001123046875000e+02,
                      le:9.2793381214141846e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:178., le:1.0995850712060928e-01 }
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
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:4.9423529052734375e+02,
                      le:6.0819022357463837e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:117, quality:136., le:2.8769841417670250e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:185, quality:189., le:3.0637255404144526e-03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.8267197265625000e+03,
                      le:8.7657392024993896e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:486., le:7.1186923980712891e-01 }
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
               splits:
                  - { var:37, quality:1.5713643798828125e+03,
                      le:2.6028752326965332e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:182, quality:3.1062500000000000e+01,
                      le:2.8185594081878662e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:32., le:5.0899201631546021e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.5560772705078125e+03,
                      le:8.3581387996673584e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.5803077392578125e+03,
                      le:1.4481587707996368e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:20, quality:26., le:5.8348846435546875e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:3.6315788269042969e+01,
                      le:5.0154745578765869e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:120, quality:1.7111110687255859e+01,
                      le:1.4303228817880154e-02 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:27, quality:18., le:5.0000000000000000e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7611774902343750e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.9754852294921875e+02,
                      le:2.8688872233033180e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:456., le:1.3470587730407715e+00 }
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
                  - { var:37, quality:5.0004220581054688e+02,
                      le:3.4288519620895386e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.3398361206054688e+02,
                      le:5.2767294645309448e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:5.1844390869140625e+01,
                      le:3.2990607619285583e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:3.1250000000000000e+01,
                      le:6.0701626539230347e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:8., le:9.6626257896423340e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:37., le:5.6956566870212555e-02 }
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
                  - { var:1, quality:129., le:4.7262825071811676e-02 }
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
                  - { var:19, quality:4.0190451049804688e+02,
                      le:1.5309385955333710e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.8046057128906250e+02,
                      le:4.0890105068683624e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.3013333129882812e+02,
                      le:4.0413960814476013e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:15., le:4.0427833795547485e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:66., le:8.4668207168579102e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1.9065274658203125e+03,
                      le:5.8548236265778542e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8120438232421875e+03,
                      le:5.7942561805248260e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1645., le:5.5394184589385986e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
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
                  - { var:4, quality:1.9592497558593750e+03,
                      le:7.4573296308517456e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.3481939697265625e+02,
                      le:6.3147830963134766e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:63, quality:6.1270428466796875e+02,
                      le:3.1543750083073974e-05 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:5.1843829345703125e+02,
                      le:1.0286634787917137e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.9619891357421875e+02,
                      le:6.0609325766563416e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.4524322509765625e+02,
                      le:8.4516811370849609e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:74., le:3.7696040235459805e-03 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:14, quality:2.9990908813476562e+02,
                      le:8.8282144069671631e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:30, quality:275., le:3.4090906381607056e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:361., le:8.1190478801727295e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.6357763671875000e+03,
                      le:9.5614033937454224e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1615., le:8.6549175903201103e-03 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:61, quality:3.3066665649414062e+01,
                      le:8.3715662360191345e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:2.8333333969116211e+01,
                      le:1.4984342455863953e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:6., le:2.5327187031507492e-02 }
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
               value: 1.
               norm_class_idx: 1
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
                  - { var:5, quality:1.7668077392578125e+03,
                      le:5.6769371032714844e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.4551141357421875e+02,
                      le:2.8948694467544556e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:3.9439416503906250e+02,
                      le:2.0093202590942383e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:411., le:7.2351098060607910e-01 }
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
                  - { var:32, quality:6.8815692138671875e+02,
                      le:3.1436422467231750e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:5.3010839843750000e+02,
                      le:8.7108014849945903e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.4385098266601562e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.1124627685546875e+02,
                      le:1.0703704357147217e+00 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:268., le:6.0465730726718903e-02 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:117, quality:5.8952381134033203e+01,
                      le:3.1250000000000000e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:6.2960525512695312e+01,
                      le:3.0530024319887161e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:5.9150001525878906e+01,
                      le:6.0796439647674561e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:3.1117647171020508e+01,
                      le:4.5084182173013687e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3.0258064270019531e+01,
                      le:7.3033785820007324e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:2.7500000000000000e+01,
                      le:5.0083553791046143e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.4133333206176758e+01,
                      le:2.3129602894186974e-02 }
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
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:8., le:1.1100000143051147e+00 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:1.8785123291015625e+03,
                      le:1.3938345015048981e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.6282432861328125e+03,
                      le:1.3676851522177458e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:3, quality:74., le:4.8417299985885620e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:3, quality:4.1840069580078125e+02,
                      le:9.4095313549041748e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:4.0161538696289062e+02,
                      le:1.4626676216721535e-02 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:13., le:1.4519058167934418e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:19., le:5.4151737689971924e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:4., le:1.0117495059967041e-01 }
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
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7663022460937500e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.1141790771484375e+02,
                      le:1.0871212482452393e+00 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:4.7042590332031250e+02,
                      le:9.9648189544677734e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:5.0400680541992188e+02,
                      le:6.3072955608367920e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:4.5417401123046875e+02,
                      le:2.1739130839705467e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:3.6734188842773438e+02,
                      le:9.9847346544265747e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.4800810241699219e+02,
                      le:6.1384543776512146e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:247., le:3.3400359749794006e-01 }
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
               splits:
                  - { var:52, quality:1.3444041442871094e+02,
                      le:2.0231621339917183e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:1.0379781341552734e+02,
                      le:4.2077951133251190e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.1554837036132812e+02,
                      le:9.5463895797729492e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:8.7220336914062500e+01,
                      le:5.3318119049072266e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5.0272727966308594e+01,
                      le:4.9572390317916870e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:22., le:1.8477836251258850e-01 }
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
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.6165817260742188e+01,
                      le:6.1971980333328247e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.4166666984558105e+01,
                      le:2.5387290865182877e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:12., le:4.8944014310836792e-01 }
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
               splits:
                  - { var:14, quality:4.7166667938232422e+01,
                      le:8.8636863231658936e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:1.0666666984558105e+01,
                      le:5.6055903434753418e-01 }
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
               depth: 8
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
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:8.0617645263671875e+01,
                      le:8.5499793291091919e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:34., le:3.0485713854432106e-02 }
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
               splits:
                  - { var:37, quality:64., le:4.5778429508209229e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:2.9812417602539062e+02,
                      le:8.3717155456542969e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.0754545593261719e+02,
                      le:4.3849118053913116e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:2.8125000000000000e+01,
                      le:8.0320513248443604e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.4142857551574707e+01,
                      le:8.4166669845581055e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:1.2250000000000000e+01,
                      le:1.2919896980747581e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8., le:4.9243517220020294e-02 }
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
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:238., le:1.1339285373687744e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:4.8333332061767578e+01,
                      le:1.3583441264927387e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:46., le:1.1647030711174011e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:18., le:4.9787235260009766e-01 }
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
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:9., le:3.7460379302501678e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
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
                  - { var:185, quality:1.5671953125000000e+03,
                      le:3.8555194623768330e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.6313402099609375e+03,
                      le:8.3900225162506104e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:4.1742010498046875e+02,
                      le:8.1650115549564362e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:169., le:4.6962127089500427e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:65, quality:1.6256812744140625e+03,
                      le:7.3628406971693039e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:1.4950078125000000e+03,
                      le:2.3461256176233292e-02 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:20., le:8.7690092623233795e-02 }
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
               splits:
                  - { var:66, quality:1502., le:9.5769008621573448e-03 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:145., le:6.9554293155670166e-01 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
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
                  - { var:0, quality:1.7612504882812500e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.6333160400390625e+02,
                      le:6.4940392971038818e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:3.4245202636718750e+02,
                      le:1.3598325848579407e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:3.4328085327148438e+02,
                      le:7.3479270935058594e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:114, quality:3.5432022094726562e+02,
                      le:5.3965388797223568e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3.5227145385742188e+02,
                      le:7.6327908039093018e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:3.5900564575195312e+02,
                      le:1.4512711763381958e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:3.5301123046875000e+02,
                      le:1.1590264737606049e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:1.7601205444335938e+02,
                      le:8.3892617840319872e-04 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:166., le:5.0670497119426727e-02 }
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
                  - { var:18, quality:15., le:4.4348135590553284e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.7617647171020508e+01,
                      le:5.1642924547195435e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.5399999618530273e+01,
                      le:5.1120713353157043e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:5., le:2.6239249855279922e-02 }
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
                  - { var:20, quality:4., le:9.9930357933044434e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.6093878173828125e+02,
                      le:5.3378665447235107e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:4.6249716186523438e+02,
                      le:1.9392032921314240e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.2172537231445312e+02,
                      le:6.9742059707641602e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:3.0410751342773438e+02,
                      le:5.5928411893546581e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:1.5666128540039062e+02,
                      le:6.0232877731323242e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:9.9633331298828125e+01,
                      le:4.4791048765182495e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:5.1130435943603516e+01,
                      le:3.1438961625099182e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.7545454025268555e+01,
                      le:9.5513653755187988e-01 }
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
               depth: 8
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
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:61, quality:1.0634131622314453e+02,
                      le:1.6514332965016365e-03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:167., le:4.7152273356914520e-02 }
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
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.9544609375000000e+03,
                      le:8.5398927330970764e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.8230115966796875e+03,
                      le:5.7489715516567230e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:16, quality:172., le:3.5985180735588074e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:454., le:2.2298082709312439e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:8., le:4.5581135153770447e-01 }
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
               value: 5.
               norm_class_idx: 5
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8932888183593750e+03,
                      le:9.1293048858642578e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6836186523437500e+03,
                      le:5.6453764438629150e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:1.6535211181640625e+02,
                      le:-9.2271491885185242e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:142., le:5.6895767338573933e-03 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1.7064321289062500e+03,
                      le:6.6248467192053795e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.6650108642578125e+03,
                      le:8.5013228654861450e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1655., le:6.3252054154872894e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:5.9184875488281250e+02,
                      le:2.4044160544872284e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:7.5524505615234375e+02,
                      le:6.4794421195983887e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.4696258544921875e+02,
                      le:5.1262217760086060e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.6324182128906250e+02,
                      le:4.1894041001796722e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:161, quality:5.5745092773437500e+02,
                      le:6.9541030097752810e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.5648095703125000e+02,
                      le:9.9840390682220459e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.1831683349609375e+02,
                      le:3.4358918666839600e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:9.9079208374023438e+01,
                      le:7.7314817905426025e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:9.7421051025390625e+01,
                      le:5.7755000889301300e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:19., le:4.6580877900123596e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:325., le:9.8809522390365601e-01 }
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
                  - { var:16, quality:1.4735728454589844e+02,
                      le:8.8602191209793091e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:1.4821951293945312e+02,
                      le:6.4766837749630213e-04 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.4907765197753906e+02,
                      le:4.0440555661916733e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:1.3001818847656250e+02,
                      le:4.7801146283745766e-03 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.0804000091552734e+02,
                      le:1.4881448447704315e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:32., le:8.4326469898223877e-01 }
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
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2926562500000000e+02,
                      le:5.2736058831214905e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.2601587677001953e+02,
                      le:2.5720050930976868e-01 }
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
                  - { var:16, quality:1.4222222328186035e+01,
                      le:8.8406592607498169e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:9., le:6.3457268476486206e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:246., le:8.3606511354446411e-02 }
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
                  - { var:0, quality:1.7707130126953125e+03,
                      le:6.8930402398109436e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:9.0720849609375000e+02,
                      le:2.8988610953092575e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:416., le:6.2914001941680908e-01 }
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
                  - { var:5, quality:6.0275152587890625e+02,
                      le:4.5655332505702972e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.9748352050781250e+02,
                      le:1.0854241847991943e+00 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:255., le:6.0639254748821259e-02 }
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
               splits:
                  - { var:6, quality:6.1545455932617188e+01,
                      le:7.6846754550933838e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:11., le:7.8035533428192139e-01 }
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
                  - { var:201, quality:1.5651206054687500e+03,
                      le:2.0251113164704293e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:19, quality:1.5298914794921875e+03,
                      le:6.4286887645721436e-02 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:66, quality:1.1294117736816406e+02,
                      le:3.1472274713451043e-05 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:6, quality:34., le:7.3087167739868164e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1911., le:5.8189285919070244e-03 }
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
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.8394798583984375e+03,
                      le:5.6769371032714844e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:40, quality:5.5208154296875000e+02,
                      le:1.9692792557179928e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:5.2381573486328125e+02,
                      le:2.2989962249994278e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:4.5851815795898438e+02,
                      le:4.9299710988998413e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:4.6846423339843750e+02,
                      le:9.1902935504913330e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.1972274780273438e+02,
                      le:7.6241111755371094e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.1900625610351562e+02,
                      le:2.5057254359126091e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.1750000000000000e+02,
                      le:2.8383161872625351e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:37, quality:4., le:5.5338972806930542e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:6.2222223281860352e+00,
                      le:3.5094574093818665e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3., le:4.6326944231987000e-01 }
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
                  - { var:7, quality:9., le:1.1433333158493042e+00 }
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
                  - { var:54, quality:2.4408261108398438e+02,
                      le:1.1167512834072113e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:1.0807691955566406e+02,
                      le:9.7648358345031738e-01 }
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:33, quality:65., le:1.0815602540969849e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.1602632141113281e+02,
                      le:4.5763786882162094e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:2.9246154785156250e+02,
                      le:8.5299104452133179e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.4758551025390625e+02,
                      le:5.0287764519453049e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:9.5000000000000000e+00,
                      le:1.7673532664775848e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:9.6000003814697266e+00,
                      le:2.4653557687997818e-02 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5., le:4.6125772595405579e-01 }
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
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.4005262756347656e+02,
                      le:5.1095314323902130e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:3.6142856597900391e+01,
                      le:1.0703704357147217e+00 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:14., le:9.9757456779479980e-01 }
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
               depth: 8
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
                  - { var:217, quality:1.8701075744628906e+02,
                      le:1.8419290427118540e-03 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.8403703308105469e+02,
                      le:5.0443804264068604e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:54., le:5.0748050212860107e-01 }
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
                  - { var:45, quality:1.9657462158203125e+03,
                      le:1.0018032480729744e-04 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.6921846923828125e+03,
                      le:1.0383089631795883e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1664., le:9.8956203460693359e-01 }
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
               splits:
                  - { var:62, quality:62., le:1.8405713140964508e-01 }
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
                  - { var:4, quality:1.9429493408203125e+03,
                      le:7.5606369972229004e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:7.7741381835937500e+02,
                      le:3.0228236317634583e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:5.5612896728515625e+02,
                      le:3.4362092614173889e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:30, quality:5.4049078369140625e+02,
                      le:3.7345904856920242e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:4.1784963989257812e+02,
                      le:9.9840390682220459e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.9987457275390625e+02,
                      le:7.2924995422363281e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:3.2341723632812500e+02,
                      le:1.7213326692581177e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:3.3330041503906250e+02,
                      le:2.4072281084954739e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:3.3714944458007812e+02,
                      le:6.3004803657531738e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:34, quality:2.3645160675048828e+01,
                      le:1.2250109016895294e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:22, quality:31., le:4.9999997019767761e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.2702432250976562e+02,
                      le:1.3361260294914246e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:3.2521621704101562e+02,
                      le:3.9485704898834229e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:3.3666667938232422e+01,
                      le:6.0922622680664062e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.5450000762939453e+01,
                      le:5.6675672531127930e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:13, quality:40., le:6.0115742683410645e-01 }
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
               splits:
                  - { var:86, quality:1.4058823585510254e+01,
                      le:8.8831476867198944e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.5133333206176758e+01,
                      le:6.3299661874771118e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:14., le:4.6447776257991791e-02 }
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
                  - { var:17, quality:15., le:2.4281257763504982e-02 }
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
                  - { var:34, quality:1.4288757324218750e+02,
                      le:1.4658458530902863e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.4888746643066406e+02,
                      le:7.0859813690185547e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.4574621582031250e+02,
                      le:2.2229103371500969e-02 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:1.9971427917480469e+01,
                      le:1.5278309583663940e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.8105262756347656e+01,
                      le:9.7204864025115967e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:19., le:9.5729553699493408e-01 }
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
               splits:
                  - { var:38, quality:7., le:6.0644614696502686e-01 }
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
                  - { var:38, quality:1.6171220397949219e+02,
                      le:6.0767966508865356e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.0362651062011719e+02,
                      le:6.0662370175123215e-02 }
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
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.5384614944458008e+01,
                      le:8.4418809413909912e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.1500000000000000e+01,
                      le:8.1405270099639893e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:4., le:1.6528785228729248e-01 }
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
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:3.2518084716796875e+02,
                      le:9.7204244136810303e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:71., le:9.2857146263122559e-01 }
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
               splits:
                  - { var:15, quality:264., le:6.4698213338851929e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:2, quality:4.5828497314453125e+02,
                      le:3.0943060293793678e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:61, quality:51., le:6.6299088299274445e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:6, quality:4.1661941528320312e+02,
                      le:7.7842807769775391e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:53, quality:375., le:6.0556478798389435e-02 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:66, quality:5.6571430206298828e+01,
                      le:5.9185607824474573e-05 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.2333333015441895e+01,
                      le:1.0847316682338715e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:68, quality:6., le:2.2925764322280884e-02 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:28, quality:1.5621833496093750e+03,
                      le:9.6168625354766846e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1571., le:4.8135590553283691e-01 }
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
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.8237713623046875e+03,
                      le:9.1293048858642578e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:77, quality:1.5036523437500000e+03,
                      le:5.9122619859408587e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.6996243896484375e+03,
                      le:6.9007277488708496e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:34, quality:1.9623666381835938e+02,
                      le:3.9676129817962646e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:4.2177776336669922e+01,
                      le:1.9981111399829388e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:45., le:2.2109539806842804e-01 }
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
                  - { var:36, quality:1.7483015441894531e+02,
                      le:5.1967300474643707e-02 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:1.7825000000000000e+02,
                      le:1.6846361104398966e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:8., le:5.4971426725387573e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:14., le:3.7396961450576782e-01 }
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
                  - { var:16, quality:1.5740051269531250e+03,
                      le:6.6557610034942627e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.5690102539062500e+03,
                      le:7.9205977916717529e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:7.7304394531250000e+02,
                      le:-5.7638108730316162e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.7833332824707031e+02,
                      le:2.0341448485851288e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:22., le:2.7327554300427437e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:4., le:2.7470931410789490e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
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
                  - { var:45, quality:6.3520098876953125e+02,
                      le:6.2453234568238258e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:169, quality:6.3940338134765625e+02,
                      le:4.0849675424396992e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.3203961181640625e+02,
                      le:9.2113238573074341e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:3.5632394409179688e+02,
                      le:7.5971406698226929e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:7.9222221374511719e+01,
                      le:1.4562916755676270e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:113, quality:81., le:1.6949152573943138e-02 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.0220013427734375e+02,
                      le:6.7069637775421143e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:2.9733538818359375e+02,
                      le:-6.4791965484619141e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.1953979492187500e+02,
                      le:8.0631244182586670e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:15., le:4.7361299395561218e-02 }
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
               splits:
                  - { var:54, quality:310., le:2.8303200006484985e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:1.2125000000000000e+01,
                      le:1.4086019992828369e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:1.1800000190734863e+01,
                      le:3.5842293873429298e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:182, quality:7.5999999046325684e+00,
                      le:2.4258475005626678e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:3.6666667461395264e+00,
                      le:3.2362460624426603e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3., le:1.9808307290077209e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:3.9058624267578125e+02,
                      le:1.0224948637187481e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.1519256591796875e+02,
                      le:3.4935984760522842e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:66., le:2.2939048707485199e-02 }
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
                  - { var:9, quality:3.6630468750000000e+02,
                      le:9.5885419845581055e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.4509387207031250e+02,
                      le:4.6592108905315399e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.7867749023437500e+02,
                      le:4.6026051044464111e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:57., le:4.9764627218246460e-01 }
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
                  - { var:34, quality:1.3117601013183594e+02,
                      le:6.5359479049220681e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:69, quality:1.2709999847412109e+02,
                      le:8.4459461504593492e-04 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:228, quality:1.2623595428466797e+02,
                      le:8.6655112681910396e-04 }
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
               splits:
                  - { var:12, quality:7., le:9.5508849620819092e-01 }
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
                  - { var:12, quality:7.3937454223632812e+01,
                      le:9.5742750167846680e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.9909091949462891e+01,
                      le:4.5642070472240448e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:5.3333332061767578e+01,
                      le:5.1973670721054077e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:4.4000000953674316e+00,
                      le:9.9913793802261353e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:5., le:9.6713364124298096e-01 }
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
               splits:
                  - { var:7, quality:3.6055557250976562e+01,
                      le:1.0916666984558105e+00 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:36., le:6.1087012290954590e-02 }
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
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:70., le:6.3532210886478424e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:0, quality:217., le:8.3286970853805542e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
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
                  - { var:66, quality:1.4553858642578125e+03,
                      le:3.1355826649814844e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:185, quality:1.3693486328125000e+03,
                      le:3.0637255404144526e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:24, quality:1.4772790527343750e+03,
                      le:5.4398244619369507e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.6292497558593750e+03,
                      le:9.4217371940612793e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.6476126708984375e+03,
                      le:4.4953066855669022e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:28, quality:1.2116591644287109e+02,
                      le:4.8232847452163696e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:1.5039030456542969e+02,
                      le:7.6183819770812988e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:1.1133333587646484e+02,
                      le:4.9457871913909912e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:77, quality:6., le:1.4556040987372398e-03 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:6.0878517150878906e+01,
                      le:3.3351641893386841e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:17., le:6.4385902881622314e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.4417419433593750e+01,
                      le:4.1795641183853149e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.1462688446044922e+01,
                      le:3.9927888661623001e-02 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.8693485260009766e+01,
                      le:6.7081052064895630e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:5.6035087585449219e+01,
                      le:5.7570803165435791e-01 }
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
                  - { var:14, quality:7.3333334922790527e+00,
                      le:8.9863383769989014e-01 }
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
                  - { var:7, quality:18., le:1.1317204236984253e+00 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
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
                  - { var:16, quality:1.6980012207031250e+03,
                      le:6.7278283834457397e-01 }
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:1.6240017089843750e+03,
                      le:4.7103155520744622e-04 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1175., le:7.2036445140838623e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:3.6184851074218750e+02,
                      le:4.1894041001796722e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.0922714233398438e+02,
                      le:8.7469178438186646e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.1302557373046875e+02,
                      le:9.0726912021636963e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.0904290771484375e+02,
                      le:8.8762676715850830e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:57., le:8.8743358850479126e-01 }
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
                  - { var:17, quality:256., le:2.1501049399375916e-02 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.0261728668212891e+02,
                      le:7.4512638151645660e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.6037713623046875e+02,
                      le:4.8930473625659943e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:223., le:6.4346039295196533e-01 }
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
                  - { var:2, quality:1.8053846740722656e+02,
                      le:2.8429858386516571e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:52., le:7.4480545520782471e-01 }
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
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:52, quality:3.5714755249023438e+02,
                      le:2.9280705377459526e-02 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:38, quality:3.5440298461914062e+02,
                      le:4.9345290660858154e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:131., le:-3.4827128052711487e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:6., le:4.9911659955978394e-01 }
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
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.9988016357421875e+03,
                      le:7.4153441190719604e-01 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:6.7559179687500000e+02,
                      le:3.5345058422535658e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.6802337646484375e+02,
                      le:4.8872672021389008e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:86, quality:3.1930252075195312e+02,
                      le:4.2194094508886337e-02 }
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
                  - { var:136, quality:5.0462594604492188e+02,
                      le:1.9577133934944868e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:4.0771902465820312e+02,
                      le:5.2678711654152721e-05 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:221, quality:4.1998037719726562e+02,
                      le:2.3069519374985248e-04 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.7135406494140625e+02,
                      le:8.3231824636459351e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:113, quality:1.5038009643554688e+02,
                      le:6.6091422922909260e-03 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:70, quality:1.0236273193359375e+02,
                      le:2.7285129763185978e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.2767884826660156e+02,
                      le:6.8930402398109436e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:1.0696899414062500e+02,
                      le:9.9834662675857544e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:181, quality:1.2315517425537109e+02,
                      le:1.4331209659576416e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:4.5466667175292969e+01,
                      le:5.6759547442197800e-02 }
            -
               depth: 11
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:14, quality:2.6888889312744141e+01,
                      le:2.2295098006725311e-01 }
            -
               depth: 12
               value: 4.
               norm_class_idx: 4
            -
               depth: 12
               value: 5.
               norm_class_idx: 5
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:27., le:6.1174035072326660e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.4493441772460938e+02,
                      le:3.0726434662938118e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.3926025390625000e+02,
                      le:5.7905025780200958e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:4.2855978393554688e+02,
                      le:6.2155002355575562e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.5009524536132812e+02,
                      le:8.9204329252243042e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:84., le:5.4678547382354736e-01 }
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
               splits:
                  - { var:7, quality:1.9035359191894531e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.0119999694824219e+02,
                      le:4.1658021509647369e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:22., le:1.4644633233547211e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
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
                  - { var:1, quality:5.8928569793701172e+01,
                      le:8.1892855465412140e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:2.0100000381469727e+01,
                      le:1.5387831954285502e-03 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.8399999618530273e+01,
                      le:1.0950852930545807e-01 }
            -
               depth: 8
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:7, quality:5., le:1.5037523508071899e+00 }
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
               depth: 6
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
               splits:
                  - { var:24, quality:3.2102499389648438e+02,
                      le:4.9023437500000000e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:320., le:5.4897428490221500e-03 }
            -
               depth: 4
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
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:61, quality:1.6289124755859375e+03,
                      le:2.5957936886698008e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1669., le:9.5614033937454224e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:9., le:7.4686229228973389e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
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
                  - { var:66, quality:1.4451519775390625e+03,
                      le:3.1472274713451043e-05 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:2.0282336425781250e+03,
                      le:5.6769371032714844e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.9709497070312500e+02,
                      le:8.0330860614776611e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:5.5930767822265625e+02,
                      le:1.1167512834072113e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.6143646240234375e+02,
                      le:9.0858554840087891e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.9797738647460938e+02,
                      le:6.0398465394973755e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:30, quality:3.8443881225585938e+02,
                      le:3.4090906381607056e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.9226049804687500e+02,
                      le:5.4908740520477295e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.5933111572265625e+02,
                      le:8.5909044742584229e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:151., le:9.8214286565780640e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:64., le:6.2612384557723999e-01 }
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
               value: 3.
               norm_class_idx: 3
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
                  - { var:37, quality:2.2154405212402344e+02,
                      le:3.3891350030899048e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:5.8492309570312500e+01,
                      le:1.6511125722900033e-03 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:65., le:3.7030614912509918e-02 }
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
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.3193766784667969e+02,
                      le:4.1652850806713104e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8276811218261719e+02,
                      le:3.3402431756258011e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.8608824157714844e+02,
                      le:1.2055893242359161e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:1.8498521423339844e+02,
                      le:5.5445271730422974e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.8499343872070312e+02,
                      le:4.0978029370307922e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.8101123046875000e+02,
                      le:7.9153454303741455e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:1.7601130676269531e+02,
                      le:8.4033614257350564e-04 }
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
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:5.6314285278320312e+01,
                      le:6.8779599666595459e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:30, quality:1.8661538696289062e+02,
                      le:3.7946429103612900e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:3.5216217041015625e+01,
                      le:5.7012724876403809e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:54, quality:37., le:2.9254302382469177e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.6503671875000000e+03,
                      le:5.3821933269500732e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:180, quality:4.3461540222167969e+01,
                      le:6.6577893448993564e-04 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:52., le:4.9932613968849182e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.6348787841796875e+03,
                      le:7.1955549716949463e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:52, quality:33., le:6.7054090322926641e-04 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:3.6020001220703125e+02,
                      le:2.1568292379379272e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:4., le:8.5787439346313477e-01 }
            -
               depth: 3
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
                  - { var:2, quality:1.8281447753906250e+03,
                      le:5.0007101148366928e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:6.0077636718750000e+02,
                      le:9.1726195812225342e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.2870794677734375e+02,
                      le:2.9082164168357849e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:3.5018521118164062e+02,
                      le:5.1295228302478790e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:15, quality:3.4550000000000000e+02,
                      le:6.2896102666854858e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4., le:6.3210785388946533e-01 }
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
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:32, quality:1.9581250000000000e+02,
                      le:3.1436422467231750e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:8.2639999389648438e+01,
                      le:4.7907489538192749e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:1.7625000000000000e+01,
                      le:8.9081674814224243e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:183, quality:11., le:1.4374631643295288e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.2166666984558105e+01,
                      le:5.8819258213043213e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:12., le:6.0631267726421356e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:137, quality:4.1608770751953125e+02,
                      le:4.0502226329408586e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:4.5925820922851562e+02,
                      le:5.3338527679443359e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.7048767089843750e+02,
                      le:9.4629120826721191e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:1.1293354797363281e+02,
                      le:1.0548522695899010e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.0408163452148438e+02,
                      le:1.1010186672210693e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:7.2285713195800781e+01,
                      le:6.0580694675445557e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:6.1500000000000000e+01,
                      le:6.2197530269622803e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:4., le:4.5582151412963867e-01 }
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
                  - { var:3, quality:2.5125000000000000e+01,
                      le:8.3387964963912964e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.6600000381469727e+01,
                      le:4.5877449214458466e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5., le:4.4823187589645386e-01 }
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
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:16., le:2.5031977891921997e-01 }
            -
               depth: 10
               value: 5.
               norm_class_idx: 5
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:176, quality:5.4153846740722656e+01,
                      le:1.0416667209938169e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:180, quality:4.8421051025390625e+01,
                      le:1.0245901066809893e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:19., le:6.9776403903961182e-01 }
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
                  - { var:116, quality:2.8497009277343750e+02,
                      le:6.2980033457279205e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:2.8918368530273438e+02,
                      le:4.3246373534202576e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:2.8510958862304688e+02,
                      le:7.4605554342269897e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:2.8460375976562500e+02,
                      le:1.2059476226568222e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:118, quality:4.6454544067382812e+01,
                      le:2.0609319210052490e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:2.0105262756347656e+01,
                      le:4.1609196923673153e-03 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.7500000000000000e+01,
                      le:6.9348129909485579e-04 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:179., le:4.6373099088668823e-02 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:2.0750817871093750e+03,
                      le:1.4786904212087393e-03 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:153, quality:1671., le:5.1917988806962967e-02 }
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
                  - { var:113, quality:416., le:3.1563311349600554e-03 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:1.7898380126953125e+03,
                      le:7.0427946746349335e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:8.1335925292968750e+02,
                      le:4.8747219145298004e-02 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:3.3902368164062500e+02,
                      le:3.5707600414752960e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:338., le:2.2892996668815613e-02 }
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
                  - { var:0, quality:7.0711425781250000e+02,
                      le:6.0609325766563416e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:5.7744842529296875e+02,
                      le:6.0404038429260254e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:106., le:9.7963225841522217e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:4.5216217041015625e+01,
                      le:2.7489626407623291e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:3.4599998474121094e+01,
                      le:2.9127725958824158e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:5.0200692749023438e+02,
                      le:9.6525094704702497e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:84, quality:289., le:3.7735849618911743e-02 }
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
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:46, quality:1.6647257080078125e+03,
                      le:3.7216224882286042e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.8041812744140625e+03,
                      le:7.7771168434992433e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:121, quality:1691., le:1.0944467037916183e-02 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:61, quality:3.2077108764648438e+02,
                      le:5.6122089736163616e-03 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:38, quality:166., le:1.7942339181900024e-01 }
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
                  - { var:35, quality:1.5004180908203125e+03,
                      le:1.5369707345962524e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:200, quality:4.8472427368164062e+02,
                      le:5.8823527069762349e-04 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:32, quality:457., le:3.2569780945777893e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.5253934326171875e+03,
                      le:9.4217371940612793e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.3680109863281250e+03,
                      le:9.6953880786895752e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:9.9400001525878906e+01,
                      le:9.6128290891647339e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:133, quality:20., le:1.2919896980747581e-03 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.9247135009765625e+03,
                      le:5.5700629949569702e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:6, quality:3.4902862548828125e+02,
                      le:7.0785713195800781e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:35, quality:1.7609101867675781e+02,
                      le:9.9917352199554443e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:122., le:8.0474936962127686e-01 }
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
               splits:
                  - { var:8, quality:6.1545455932617188e+01,
                      le:6.5514153242111206e-01 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:7.2500000000000000e+00,
                      le:1.2249455451965332e+00 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:8., le:2.5476250797510147e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:2.0636399841308594e+02,
                      le:6.7973514087498188e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:149., le:2.8914403915405273e-01 }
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
               splits:
                  - { var:7, quality:1.5281329345703125e+02,
                      le:1.1055555343627930e+00 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:9.3776863098144531e+01,
                      le:1.5516811609268188e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:7.1980003356933594e+01,
                      le:4.9380803108215332e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:28, quality:6.9194030761718750e+01,
                      le:4.8117154836654663e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4.0857143402099609e+01,
                      le:6.0892075300216675e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:2.1470588684082031e+01,
                      le:2.5591295212507248e-02 }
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
                  - { var:15, quality:76., le:3.4140479564666748e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:3.2736795043945312e+02,
                      le:9.1541135311126709e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.2185184478759766e+01,
                      le:6.2355309724807739e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.3319999694824219e+01,
                      le:8.1349205970764160e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:25., le:3.5728725790977478e-01 }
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.2030734252929688e+02,
                      le:9.5310211181640625e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:1.0371014404296875e+02,
                      le:9.9845266342163086e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:8.9857040405273438e+01,
                      le:1.7174310982227325e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:43., le:6.9727563858032227e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:62, quality:4.9279571533203125e+01,
                      le:6.8681320408359170e-04 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:7.8483551025390625e+01,
                      le:4.1247535496950150e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:3.0566667556762695e+01,
                      le:9.4343435764312744e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.8333333969116211e+01,
                      le:3.9580345153808594e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:5., le:5.1548339426517487e-02 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:59., le:8.3098363876342773e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.5125735473632812e+02,
                      le:6.1158162355422974e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:2.4536567687988281e+02,
                      le:9.8062503337860107e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:2.4212791442871094e+02,
                      le:8.5034011863172054e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.4829301452636719e+02,
                      le:3.9675980806350708e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:3.8090908050537109e+01,
                      le:4.6361200511455536e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:1.2399999618530273e+01,
                      le:6.1841630935668945e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.6571428298950195e+01,
                      le:6.9205582141876221e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.1142857551574707e+01,
                      le:7.0909363031387329e-01 }
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.1533118438720703e+02,
                      le:9.6838760375976562e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:8.9688888549804688e+01,
                      le:9.6062743663787842e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:90., le:7.9682540893554688e-01 }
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
               splits:
                  - { var:10, quality:3., le:6.5786552429199219e-01 }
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
                  - { var:36, quality:2.6533332824707031e+01,
                      le:1.6000667214393616e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.2333333015441895e+01,
                      le:8.8911747932434082e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:6., le:4.9211806058883667e-01 }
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
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:33, quality:1.4841091308593750e+03,
                      le:5.6294143199920654e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:2.0020485839843750e+03,
                      le:4.9091976135969162e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:152, quality:5.9025152587890625e+02,
                      le:8.7163234129548073e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:5.4689843750000000e+02,
                      le:1.2719827890396118e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:4.1964816284179688e+02,
                      le:2.8988610953092575e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:311., le:3.5160109400749207e-02 }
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
                  - { var:15, quality:1.3517323303222656e+02,
                      le:3.1487029790878296e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:7.4516670227050781e+01,
                      le:5.7973176240921021e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:166, quality:7.6438598632812500e+01,
                      le:3.8633011281490326e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:8.1633331298828125e+01,
                      le:2.6403993368148804e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:181, quality:5.4642856597900391e+01,
                      le:1.5783664584159851e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:28., le:1.2260845303535461e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:3.5032891845703125e+02,
                      le:1.6484591364860535e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3.5764892578125000e+02,
                      le:4.2824545502662659e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:3.6000134277343750e+02,
                      le:2.5247655808925629e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.4865165710449219e+02,
                      le:1.5099491924047470e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.0119779968261719e+02,
                      le:9.0555554628372192e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:91., le:7.0464289188385010e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:8.9299247741699219e+01,
                      le:6.6550117731094360e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:8.9058822631835938e+01,
                      le:4.1416816413402557e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.5500000000000000e+01,
                      le:4.1143602132797241e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3., le:7.4705600738525391e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.2529411315917969e+01,
                      le:6.8173974752426147e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:1.2500000000000000e+01,
                      le:6.1133611202239990e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:9.6000003814697266e+00,
                      le:3.4022054076194763e-01 }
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
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:2.6597894287109375e+02,
                      le:4.9618041515350342e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:212., le:3.6730742454528809e-01 }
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
                  - { var:2, quality:1.0189583587646484e+02,
                      le:3.9239980280399323e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:9.0340911865234375e+01,
                      le:1.1339285373687744e+00 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:22, quality:88., le:1.9008263945579529e-01 }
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
                  - { var:69, quality:6.2857141494750977e+00,
                      le:2.0242915488779545e-03 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:36, quality:7., le:3.2490655779838562e-02 }
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:2.9500000000000000e+01,
                      le:1.6791573166847229e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:4., le:6.1281938105821609e-02 }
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
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:1591., le:4.2045456171035767e-01 }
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
                  - { var:185, quality:538., le:4.9370575696229935e-02 }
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
                  - { var:65, quality:1.4590480957031250e+03,
                      le:1.2097889557480812e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.5306763916015625e+03,
                      le:6.6109031438827515e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:2.0167796630859375e+03,
                      le:5.7489715516567230e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:6.3301153564453125e+02,
                      le:1.5369707345962524e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:5.3100476074218750e+02,
                      le:1.0940796136856079e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.3440318298339844e+02,
                      le:7.6243019104003906e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:2.0690341186523438e+02,
                      le:9.0528917312622070e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:2.0236610412597656e+02,
                      le:4.4487878680229187e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.6584518432617188e+02,
                      le:9.9840390682220459e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5.0631580352783203e+01,
                      le:9.9784624576568604e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.5500000000000000e+01,
                      le:2.9778489843010902e-03 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:16., le:6.3609051704406738e-01 }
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
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:1.8854588317871094e+02,
                      le:5.3125590085983276e-01 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:9.1401420593261719e+01,
                      le:9.4990074634552002e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:37., le:1.3610924780368805e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:6.7035713195800781e+01,
                      le:4.0840393304824829e-01 }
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
                  - { var:2, quality:105., le:3.3657297492027283e-02 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1.7070191650390625e+03,
                      le:9.8782658576965332e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1667., le:6.7542839050292969e-01 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:84, quality:3.6312298583984375e+02,
                      le:6.0728746466338634e-03 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:3.6966665649414062e+02,
                      le:8.3720967173576355e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:3.5000000000000000e+00,
                      le:3.2639902830123901e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:3., le:-1.9218944013118744e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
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
               value: 2.
               norm_class_idx: 2
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.7457840576171875e+03,
                      le:4.9892596900463104e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:53, quality:5.2787463378906250e+02,
                      le:1.4227642118930817e-01 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:4.8609436035156250e+02,
                      le:-5.3260147571563721e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.1538354492187500e+02,
                      le:1.7797619104385376e+00 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:5.4009857177734375e+02,
                      le:3.0908539891242981e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.4001428222656250e+02,
                      le:8.1924337148666382e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:140., le:6.1213004589080811e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:13, quality:184., le:6.7068576812744141e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:2.2723385620117188e+02,
                      le:2.5256177410483360e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:1.0353571319580078e+02,
                      le:9.5505046844482422e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:4.0842857360839844e+01,
                      le:7.0345616340637207e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:2.2399999618530273e+01,
                      le:8.9312177896499634e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.7586206436157227e+01,
                      le:9.9931883811950684e-01 }
            -
               depth: 7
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.5131417846679688e+02,
                      le:4.9460601806640625e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:1.5068275451660156e+02,
                      le:8.8753813505172729e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:2.4516128540039062e+01,
                      le:8.8522005081176758e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:31., le:3.9519929885864258e-01 }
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
                  - { var:17, quality:1.3124562072753906e+02,
                      le:2.9998481273651123e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4.9603775024414062e+01,
                      le:1.1865954101085663e-01 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4.6882354736328125e+01,
                      le:1.2134511768817902e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:1.4333333015441895e+01,
                      le:6.7935228347778320e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:8, quality:4., le:6.0424447059631348e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:4., le:1.2092825025320053e-01 }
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
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:2.3492424011230469e+01,
                      le:6.7666667699813843e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:2.6090909957885742e+01,
                      le:2.7590718120336533e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:22., le:1.2291435003280640e+00 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:1.9848513183593750e+03,
                      le:8.6840361356735229e-02 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:1.5867816162109375e+03,
                      le:8.1279766559600830e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:5.6200000762939453e+01,
                      le:6.6548073291778564e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:40., le:8.9337721467018127e-02 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:169, quality:1.5660114746093750e+03,
                      le:5.0505050458014011e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1565., le:8.8780450820922852e-01 }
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
                  - { var:0, quality:1.7765040283203125e+03,
                      le:7.0217490196228027e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:5.2008258056640625e+02,
                      le:7.2579365968704224e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5.3696051025390625e+02,
                      le:4.6579805016517639e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:2.2718251037597656e+02,
                      le:4.8236063122749329e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:68, quality:9.9809928894042969e+01,
                      le:3.5217592958360910e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:1.0384799957275391e+02,
                      le:2.5275969505310059e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:5.3839286804199219e+01,
                      le:3.7280701100826263e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:8.0297294616699219e+01,
                      le:3.4913312643766403e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:25, quality:5.8228572845458984e+01,
                      le:2.6501766405999660e-03 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:54, quality:35., le:1.3869625329971313e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:23., le:3.5176347941160202e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.7830120849609375e+02,
                      le:2.8557956218719482e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:166., le:8.0499017238616943e-01 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:4.1473272705078125e+02,
                      le:1.4665319584310055e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:3.6416128540039062e+02,
                      le:3.2945998013019562e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:62., le:7.1117573976516724e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:2.4539700317382812e+02,
                      le:8.3727240562438965e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:65, quality:1.2416546630859375e+02,
                      le:6.8399455631151795e-04 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:1.2571533203125000e+02,
                      le:5.2351808547973633e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:1.2387500000000000e+02,
                      le:6.2972289742901921e-04 }
            -
               depth: 8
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:129., le:6.1791479587554932e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:85., le:7.2493630647659302e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:21, quality:1.8324279785156250e+03,
                      le:3.0580365657806396e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:32, quality:1809., le:3.1864672899246216e-01 }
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
                  - { var:5, quality:3.8977590942382812e+02,
                      le:8.6818106472492218e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:55., le:8.3167210221290588e-02 }
            -
               depth: 4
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
                  - { var:8, quality:3.8263162231445312e+02,
                      le:6.3416498899459839e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:366., le:3.2955866307020187e-02 }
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
               splits:
                  - { var:36, quality:41., le:2.6746906805783510e-03 }
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:1.5129429931640625e+03,
                      le:6.5837204456329346e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:152, quality:5.2378344726562500e+02,
                      le:7.8771170228719711e-04 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:9, quality:4.5604275512695312e+02,
                      le:9.6029186248779297e-01 }
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:173, quality:421., le:3.3068782067857683e-04 }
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
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:38, quality:50., le:8.7340757250785828e-02 }
            -
               depth: 4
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.5646162109375000e+03,
                      le:7.1863424777984619e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.9330493164062500e+02,
                      le:6.3176459074020386e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:4.5244696044921875e+02,
                      le:7.2145503759384155e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:2.3209680175781250e+02,
                      le:8.9782392978668213e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:1.1289512634277344e+02,
                      le:9.9674904346466064e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:7.8666664123535156e+01,
                      le:9.8242139816284180e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3., le:6.1031746864318848e-01 }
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
               splits:
                  - { var:36, quality:5.8838520050048828e+01,
                      le:6.2943957746028900e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:4.5428569793701172e+01,
                      le:9.0555554628372192e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:5., le:2.9067707061767578e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:4., le:5.9209841489791870e-01 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:2.5079999923706055e+01,
                      le:5.0570124387741089e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.3500000000000000e+01,
                      le:6.6009855270385742e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4., le:1.5519991517066956e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.4809278869628906e+02,
                      le:3.5235553979873657e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:8, quality:1.2409999847412109e+02,
                      le:5.9804034233093262e-01 }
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
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:3.1165542602539062e+02,
                      le:1.2832779902964830e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:4.1239999389648438e+02,
                      le:5.8422255516052246e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.2150131225585938e+02,
                      le:-6.6466116905212402e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:35, quality:1.9863327026367188e+02,
                      le:9.9846953153610229e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.1048782348632812e+01,
                      le:1.1460101604461670e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:41., le:5.9224838018417358e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:183, quality:1.6418452453613281e+02,
                      le:8.5480093955993652e-02 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
            -
               depth: 9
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
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.1605264282226562e+02,
                      le:5.6527864933013916e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:38., le:6.6797807812690735e-02 }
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
                  - { var:20, quality:1.2014556884765625e+03,
                      le:4.9747473001480103e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:5.0333334350585938e+02,
                      le:5.0021864473819733e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:1.0624927520751953e+02,
                      le:4.8268958926200867e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:6.5173912048339844e+01,
                      le:8.5616437718272209e-04 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:46., le:7.1087211370468140e-01 }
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
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:4.3045455932617188e+01,
                      le:8.0627703666687012e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:44., le:6.8026021122932434e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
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
               splits:
                  - { var:19, quality:8.4532141113281250e+02,
                      le:1.6229312121868134e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:8.5919116210937500e+02,
                      le:4.9595403671264648e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9.6666669845581055e+00,
                      le:7.2140520811080933e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3., le:3.1205666065216064e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:8.5020001220703125e+02,
                      le:5.6270587444305420e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:40., le:9.6277630329132080e-01 }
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
                  - { var:33, quality:1.5384158935546875e+03,
                      le:5.8561608195304871e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.4764161376953125e+03,
                      le:9.3772006034851074e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:1.5445030517578125e+03,
                      le:2.9103553295135498e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:26, quality:1.4422830810546875e+03,
                      le:1.0646998882293701e-02 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:25, quality:1.4621207275390625e+03,
                      le:2.2540956269949675e-03 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:1.4354515380859375e+03,
                      le:6.3736200332641602e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.8666666030883789e+01,
                      le:9.1855454444885254e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:1.6666666030883789e+01,
                      le:4.3358904123306274e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:3., le:8.3099997043609619e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:9., le:6.2568569183349609e-01 }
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
               splits:
                  - { var:27, quality:1.4246561279296875e+03,
                      le:5.4330706596374512e-02 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:9.7346722412109375e+02,
                      le:8.5401833057403564e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:85, quality:9.9207440185546875e+02,
                      le:6.8806856870651245e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:10, quality:9.8504229736328125e+02,
                      le:8.7441170215606689e-01 }
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:9.8546356201171875e+02,
                      le:7.8549706935882568e-01 }
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:13., le:8.8176381587982178e-01 }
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:980., le:6.5684795379638672e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:61., le:5.4894179105758667e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:2.7166625976562500e+02,
                      le:9.2274534702301025e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:182, quality:2.3757968139648438e+02,
                      le:4.6161092817783356e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:116, quality:2.3687657165527344e+02,
                      le:3.3142469823360443e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:112, quality:1.7723019409179688e+02,
                      le:2.2433132398873568e-03 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:1.8082501220703125e+02,
                      le:9.9729323387145996e-01 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:69, quality:1.9061430358886719e+02,
                      le:1.8724067136645317e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:1.5405128479003906e+02,
                      le:2.5091497227549553e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:62, quality:1.5247058105468750e+02,
                      le:1.8446486210450530e-03 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:17., le:7.6869058609008789e-01 }
            -
               depth: 12
               value: 2.
               norm_class_idx: 2
            -
               depth: 12
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:51., le:4.2278967797756195e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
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
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:122., le:3.3189050853252411e-02 }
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
                  - { var:166, quality:3.4250000000000000e+01,
                      le:6.1227492988109589e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:8., le:-3.7230983376502991e-01 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:7.7512603759765625e+01,
                      le:9.5419847639277577e-04 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:7.3373832702636719e+01,
                      le:8.9999997615814209e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:55, quality:6.7176467895507812e+01,
                      le:2.4687172845005989e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:69, quality:6.6969696044921875e+01,
                      le:2.2605836391448975e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:7.0050849914550781e+01,
                      le:1.2402307987213135e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:5.5205127716064453e+01,
                      le:1.8984479829668999e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:39., le:5.8589744567871094e-01 }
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
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:35., le:6.2402290105819702e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:201, quality:3.0891598510742188e+02,
                      le:2.0251113164704293e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:3.4775219726562500e+02,
                      le:5.7570850849151611e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.4495602416992188e+02,
                      le:8.9417958259582520e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:24, quality:2.9959753417968750e+02,
                      le:9.9479162693023682e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.8948025512695312e+02,
                      le:7.4797010421752930e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.0860382080078125e+02,
                      le:6.4269500970840454e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:3.0888732910156250e+02,
                      le:1.9657471776008606e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.0252182769775391e+02,
                      le:1.2111635506153107e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:31, quality:16., le:2.8473739512264729e-03 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
            -
               depth: 11
               value: 4.
               norm_class_idx: 4
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.0612281036376953e+02,
                      le:5.2480936050415039e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:9.4180183410644531e+01,
                      le:8.3752092905342579e-04 }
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
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:113, quality:16., le:1.6863406635820866e-03 }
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
                  - { var:2, quality:9., le:5.7872883975505829e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:4., le:1.1864425241947174e-01 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:35., le:1.0762107372283936e+00 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:36, quality:8.2513763427734375e+01,
                      le:1.2501393258571625e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:38, quality:8.0311599731445312e+01,
                      le:5.9788691997528076e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:2.5604650497436523e+01,
                      le:9.9835050106048584e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:3.2629631042480469e+01,
                      le:7.0341432094573975e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:1.7454545974731445e+01,
                      le:6.9979423284530640e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.8470588684082031e+01,
                      le:4.5343048870563507e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:17., le:8.9955294132232666e-01 }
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
               depth: 9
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
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:52., le:9.4652438163757324e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:201, quality:515., le:2.7864992618560791e-02 }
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
                  - { var:35, quality:1.5374975585937500e+03,
                      le:1.5369707345962524e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:21, quality:622., le:2.3627616465091705e-01 }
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
                  - { var:11, quality:1.3848320312500000e+03,
                      le:6.9816470146179199e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.1951446533203125e+03,
                      le:9.2165756225585938e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:13, quality:7.6609521484375000e+02,
                      le:7.9724705219268799e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:2, quality:21., le:5.1614586263895035e-02 }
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
                  - { var:4, quality:6.9910473632812500e+02,
                      le:6.4229655265808105e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:118, quality:2.7275897216796875e+02,
                      le:2.1930092573165894e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:85, quality:7.4222221374511719e+01,
                      le:4.6296296641230583e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:2.8122762680053711e+01,
                      le:1.0799807310104370e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:65, quality:1.5125000000000000e+01,
                      le:6.7385443253442645e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:16., le:4.5810809731483459e-01 }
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
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:2.3677419662475586e+01,
                      le:2.1324969828128815e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:9, quality:1.7084033966064453e+01,
                      le:9.0351778268814087e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:20, quality:14., le:5.0000000000000000e-01 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:65, quality:2.1669528198242188e+02,
                      le:9.9601596593856812e-04 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:2.1942424011230469e+02,
                      le:8.1325387954711914e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:19, quality:2.2703540039062500e+02,
                      le:8.2755558192729950e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:2.2225807189941406e+02,
                      le:5.5694448947906494e-01 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:8, quality:31., le:5.5486112833023071e-01 }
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
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6.3765942382812500e+02,
                      le:6.0616992413997650e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.1191891479492188e+02,
                      le:8.9126652479171753e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:2.5659420776367188e+02,
                      le:6.6678524017333984e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:276., le:4.5953519642353058e-02 }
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
                  - { var:9, quality:20., le:8.2301586866378784e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:133., le:8.1262372434139252e-02 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:118, quality:8.8148229980468750e+02,
                      le:5.3233914077281952e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:8.4367443847656250e+02,
                      le:2.6032277382910252e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:7.6607318115234375e+02,
                      le:3.3176735043525696e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:7.6233331298828125e+02,
                      le:7.3304742574691772e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6., le:8.0427736043930054e-01 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:123., le:-5.5045628547668457e-01 }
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
                  - { var:114, quality:48., le:6.2326844781637192e-03 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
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
                  - { var:5, quality:1.8203686523437500e+03,
                      le:5.7942561805248260e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:185, quality:6.1262237548828125e+02,
                      le:2.5252525229007006e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:52, quality:5.7488189697265625e+02,
                      le:9.8619330674409866e-04 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:9, quality:5.1293603515625000e+02,
                      le:9.2274534702301025e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:4.2935195922851562e+02,
                      le:8.0655819177627563e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:354., le:3.1553335487842560e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.5999999046325684e+00,
                      le:3.3844113349914551e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:17, quality:5., le:2.3750834167003632e-02 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:308., le:2.9930029064416885e-02 }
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
                  - { var:39, quality:2.1994737243652344e+02,
                      le:2.6692228391766548e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:54, quality:2.2963105773925781e+02,
                      le:6.0835266113281250e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.9285160827636719e+02,
                      le:7.9170858860015869e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:1.9217082214355469e+02,
                      le:1.5960584860295057e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:62, quality:1.6625898742675781e+02,
                      le:6.9348129909485579e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:1.9145085144042969e+02,
                      le:3.2613122463226318e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:28., le:4.1747160255908966e-02 }
            -
               depth: 10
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
               splits:
                  - { var:66, quality:1.7136289978027344e+02,
                      le:6.8306009052321315e-04 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:1.7847375488281250e+02,
                      le:4.4743731617927551e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:74., le:3.9533147215843201e-01 }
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
                  - { var:9, quality:1.4831951904296875e+02,
                      le:9.7715771198272705e-01 }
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
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:46., le:4.6803023666143417e-02 }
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
                  - { var:46, quality:1.7589685058593750e+03,
                      le:3.6949451896362007e-05 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:15, quality:1.6812255859375000e+03,
                      le:1.2457511574029922e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:84, quality:2.3375199890136719e+02,
                      le:3.7495311698876321e-04 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:65, quality:2.0686904907226562e+02,
                      le:1.1710973194567487e-04 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:7.1010444641113281e+01,
                      le:1.0218719393014908e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:66, quality:67., le:1.0979485698044300e-02 }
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
               splits:
                  - { var:35, quality:20., le:5.2039629220962524e-01 }
            -
               depth: 7
               value: 5.
               norm_class_idx: 5
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:35, quality:163., le:5.6870615482330322e-01 }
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
                  - { var:33, quality:1.4895955810546875e+03,
                      le:5.0254277884960175e-02 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:2.0561901855468750e+03,
                      le:5.6732133030891418e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:9, quality:6.3258575439453125e+02,
                      le:9.2274534702301025e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:4.1228933715820312e+02,
                      le:8.7643551826477051e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:84, quality:9.2654136657714844e+01,
                      le:6.4655174501240253e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:86, quality:1.0922413635253906e+02,
                      le:5.8091286569833755e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:1.0088288116455078e+02,
                      le:2.7147170901298523e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.0516981506347656e+02,
                      le:5.7028204202651978e-02 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:1.0138461303710938e+02,
                      le:2.7557145804166794e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:10., le:1.5197568573057652e-03 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:6., le:3.8493168354034424e-01 }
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
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:52, quality:3.3502380371093750e+02,
                      le:2.8448276221752167e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:96, quality:3.3202395629882812e+02,
                      le:1.8518518190830946e-03 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:14, quality:3.3200601196289062e+02,
                      le:-5.4672372341156006e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:4, quality:333., le:7.0476669073104858e-01 }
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
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:30, quality:4.8909497070312500e+02,
                      le:3.7946429103612900e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:4.5924386596679688e+02,
                      le:6.4938342571258545e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:611., le:6.0609325766563416e-02 }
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
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:73, quality:1630., le:1.8037518020719290e-04 }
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
                  - { var:34, quality:4.8104138183593750e+02,
                      le:2.6289620436728001e-03 }
            -
               depth: 2
               value: 3.
               norm_class_idx: 3
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:5, quality:435., le:6.5445728600025177e-02 }
            -
               depth: 3
               value: 3.
               norm_class_idx: 3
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
                  - { var:61, quality:1.5833861083984375e+03,
                      le:8.1585887819528580e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:1.4409702148437500e+03,
                      le:9.4217592477798462e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:200, quality:1.3473116455078125e+03,
                      le:5.8823527069762349e-04 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.3694705810546875e+03,
                      le:2.3696682183071971e-04 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:167, quality:5.0755911254882812e+02,
                      le:3.8880249485373497e-04 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:173, quality:4.5556973266601562e+02,
                      le:1.9538882770575583e-04 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:6.0567156982421875e+02,
                      le:3.0919233337044716e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:3.5364794921875000e+02,
                      le:8.7432992458343506e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.5294992065429688e+02,
                      le:3.7473007105290890e-03 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.5316960144042969e+02,
                      le:4.8685647547245026e-02 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:2.4666666030883789e+01,
                      le:7.0673072338104248e-01 }
            -
               depth: 11
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:38, quality:1.0222222328186035e+01,
                      le:6.7071628570556641e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:1.3401492309570312e+02,
                      le:1.1653433740139008e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:1.3203448486328125e+02,
                      le:9.1041666269302368e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:12, quality:64., le:8.7221753597259521e-01 }
            -
               depth: 10
               value: 2.
               norm_class_idx: 2
            -
               depth: 10
               value: 4.
               norm_class_idx: 4
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:5, quality:4.3636764526367188e+02,
                      le:3.5914208739995956e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:136., le:6.4278960227966309e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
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
                  - { var:5, quality:1.0544918212890625e+03,
                      le:5.6053079664707184e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:7.2955375671386719e+01,
                      le:9.0278673171997070e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:4.4738311767578125e+01,
                      le:5.1699675619602203e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:35, quality:3.4877552032470703e+01,
                      le:9.9935233592987061e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:3.6082050323486328e+01,
                      le:7.0606380701065063e-01 }
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:3.2333332061767578e+01,
                      le:7.4351668357849121e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.1666666984558105e+01,
                      le:7.4157595634460449e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.0666666984558105e+01,
                      le:7.2497218847274780e-01 }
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
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:1.6090909957885742e+01,
                      le:1.4802290825173259e-03 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:14, quality:8.3333330154418945e+00,
                      le:8.8145911693572998e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:6., le:3.1316954642534256e-02 }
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
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:46., le:6.1199069023132324e-02 }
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
                  - { var:137, quality:2.7968380737304688e+02,
                      le:4.0816326509229839e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.1763018798828125e+02,
                      le:6.9734632968902588e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:3.7420065307617188e+02,
                      le:8.2086539268493652e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:68, quality:6.3739727020263672e+01,
                      le:6.3856958877295256e-04 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:73., le:1.9991520792245865e-02 }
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
                  - { var:165, quality:3.1272268676757812e+02,
                      le:1.0330578079447150e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:84, quality:1.8750210571289062e+02,
                      le:9.0744101908057928e-04 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:37, quality:2.0196575927734375e+02,
                      le:3.2990607619285583e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:1.9293905639648438e+02,
                      le:5.0642035901546478e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.6562014770507812e+02,
                      le:2.4214468896389008e-02 }
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:4.4400001525878906e+01,
                      le:2.3991566151380539e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:45., le:4.0575206279754639e-02 }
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
                  - { var:17, quality:1.2912850952148438e+02,
                      le:2.5100722908973694e-02 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:1.6666666030883789e+01,
                      le:1.4800970256328583e-01 }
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
                  - { var:1, quality:1.1303704071044922e+02,
                      le:5.1625147461891174e-02 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:39., le:2.9840271919965744e-02 }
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
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:4.7466667175292969e+01,
                      le:5.0301331281661987e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:117, quality:27., le:2.1150591969490051e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:8., le:7.9105335474014282e-01 }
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
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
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
      -
         nodes:
            -
               depth: 0
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:54, quality:1.2189272460937500e+03,
                      le:2.3335881996899843e-03 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:165, quality:8.0149426269531250e+02,
                      le:3.1016018241643906e-02 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:33, quality:7.3877685546875000e+02,
                      le:5.1292695105075836e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:5.1350769042968750e+02,
                      le:9.2042601108551025e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:2.0404167175292969e+02,
                      le:8.3928239345550537e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:190., le:5.0987589359283447e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:4., le:7.1585500240325928e-01 }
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
               splits:
                  - { var:137, quality:4.8942205810546875e+02,
                      le:4.0502226329408586e-04 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:181, quality:5.1322937011718750e+02,
                      le:1.3241524994373322e-01 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:5.3659606933593750e+02,
                      le:2.8761686757206917e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:4.0400503540039062e+02,
                      le:3.0312236398458481e-02 }
            -
               depth: 8
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:1, quality:396., le:3.4799098968505859e-02 }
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
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 3.
               norm_class_idx: 3
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:16, quality:533., le:3.6655724048614502e-01 }
            -
               depth: 4
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:453., le:5.0525475293397903e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.1392252197265625e+03,
                      le:5.7513222098350525e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:3.5480502319335938e+02,
                      le:6.0616992413997650e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:159., le:6.6779732704162598e-02 }
            -
               depth: 4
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
                  - { var:1, quality:971., le:1.4776699244976044e-01 }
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
                  - { var:118, quality:1.3245899658203125e+03,
                      le:1.2552580237388611e-01 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:1.6200671386718750e+03,
                      le:1.4980629086494446e-01 }
            -
               depth: 2
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:217, quality:607., le:6.1274511972442269e-04 }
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
               splits:
                  - { var:39, quality:1.3298997802734375e+03,
                      le:3.2410398125648499e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:112, quality:1.3473482666015625e+03,
                      le:2.6579352561384439e-03 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1.9516207275390625e+03,
                      le:5.5596053600311279e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:3.9603118896484375e+02,
                      le:3.3621263504028320e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:165, quality:3.6348532104492188e+02,
                      le:1.0330578079447150e-03 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:33, quality:1.9949162292480469e+02,
                      le:1.6043920768424869e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:2.0559022521972656e+02,
                      le:6.1200714111328125e-01 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:17, quality:1.1534814453125000e+02,
                      le:2.4270810186862946e-02 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:1.2179674530029297e+02,
                      le:1.0900537967681885e+00 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:1.1701754760742188e+02,
                      le:7.1437627077102661e-01 }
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
               splits:
                  - { var:11, quality:1.3305000305175781e+02,
                      le:6.7799538373947144e-01 }
            -
               depth: 10
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.1472257995605469e+02,
                      le:3.9590832591056824e-01 }
            -
               depth: 11
               value: 1.
               norm_class_idx: 1
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:37, quality:1.0489768981933594e+02,
                      le:3.3082392811775208e-01 }
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 12
               value: 0.
               norm_class_idx: 0
            -
               depth: 10
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:37., le:6.7063492536544800e-01 }
            -
               depth: 11
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:52, quality:4.5000000000000000e+00,
                      le:6.7158892750740051e-02 }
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
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 1
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:25, quality:2.8098352050781250e+02,
                      le:5.1330463029444218e-03 }
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:62, quality:1.9680000305175781e+02,
                      le:1.7497933004051447e-03 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
            -
               depth: 2
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:34, quality:169., le:2.4051338434219360e-02 }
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
                  - { var:16, quality:1.5515510253906250e+03,
                      le:6.5756666660308838e-01 }
            -
               depth: 1
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:201, quality:601., le:4.0716610965318978e-04 }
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
                  - { var:37, quality:1.7213424072265625e+03,
                      le:5.7007926702499390e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:5.1151608276367188e+02,
                      le:9.1996097564697266e-01 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:2, quality:3.0742645263671875e+02,
                      le:2.8383161872625351e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:2.0339999389648438e+02,
                      le:2.2595752030611038e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:11, quality:45., le:5.8611106872558594e-01 }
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
                  - { var:24, quality:1.5827516174316406e+02,
                      le:4.9084666371345520e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:1.1803092956542969e+02,
                      le:7.4614500999450684e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:8.8111114501953125e+01,
                      le:5.8696553111076355e-02 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:18., le:8.3477497100830078e-01 }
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
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.5566824340820312e+02,
                      le:9.1408395767211914e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:4.6205023193359375e+02,
                      le:9.9846953153610229e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:87, quality:3.3909524536132812e+02,
                      le:8.6214348673820496e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:3.2834408569335938e+02,
                      le:8.5833019018173218e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:8.6882354736328125e+01,
                      le:1.7156747635453939e-03 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.4333333015441895e+01,
                      le:3.0858131125569344e-02 }
            -
               depth: 9
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:18, quality:6., le:4.9703460931777954e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:286., le:6.0609325766563416e-02 }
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
                  - { var:54, quality:8.1242225646972656e+01,
                      le:2.4655713140964508e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:0, quality:7.3111114501953125e+01,
                      le:5.2290678024291992e-02 }
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:9, quality:18., le:9.1187739372253418e-01 }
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
                  - { var:14, quality:36., le:8.9227950572967529e-01 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:100, quality:1.3544407958984375e+03,
                      le:1.0729613713920116e-03 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:7, quality:1.5705013427734375e+03,
                      le:9.2982459068298340e-01 }
            -
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:1, quality:1475., le:5.2049089223146439e-02 }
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
               splits:
                  - { var:9, quality:1.0680493927001953e+02,
                      le:7.6681029796600342e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:116, quality:10., le:2.2033898159861565e-02 }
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
               splits:
                  - { var:19, quality:1.2203628540039062e+02,
                      le:8.1478491425514221e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:164, quality:23., le:3.8850039709359407e-04 }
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
                  - { var:0, quality:133., le:5.4337672889232635e-02 }
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:1.1781818389892578e+01,
                      le:9.0039181709289551e-01 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:6, quality:5., le:6.9287216663360596e-01 }
            -
               depth: 9
               value: 4.
               norm_class_idx: 4
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:34, quality:3., le:3.6373388767242432e-01 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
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
                  - { var:201, quality:1.2568094482421875e+03,
                      le:2.0424836839083582e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:37, quality:1.4951215820312500e+03,
                      le:5.7013034820556641e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.5446249389648438e+02,
                      le:4.1565230488777161e-01 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:0, quality:2.6714999389648438e+02,
                      le:7.3775544762611389e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:17, quality:1.0281850433349609e+02,
                      le:3.3315867185592651e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:5.7840000152587891e+01,
                      le:6.1338640749454498e-02 }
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
                  - { var:16, quality:98., le:8.8365668058395386e-01 }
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
                  - { var:10, quality:2.0211111450195312e+02,
                      le:8.0609440803527832e-01 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:3, quality:18., le:6.8037950992584229e-01 }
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
                  - { var:5, quality:5.2728430175781250e+02,
                      le:3.0531629920005798e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:113, quality:1.9301046752929688e+02,
                      le:6.8326584994792938e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:7, quality:191., le:1.4389140605926514e+00 }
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
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:38, quality:4.3058114624023438e+02,
                      le:6.8066680431365967e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:39, quality:3.9404974365234375e+02,
                      le:1.2459079921245575e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:4.2792074584960938e+02,
                      le:9.9839556217193604e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:8, quality:3.2211764526367188e+02,
                      le:5.3949177265167236e-01 }
            -
               depth: 8
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:165, quality:17., le:6.4377682283520699e-03 }
            -
               depth: 9
               value: 5.
               norm_class_idx: 5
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
               splits:
                  - { var:61, quality:1.3607246398925781e+02,
                      le:6.8681320408359170e-04 }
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
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:67, quality:40., le:2.4443902657367289e-04 }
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
                  - { var:39, quality:110., le:3.9653126150369644e-03 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 5.
               norm_class_idx: 5
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:39, quality:1.3337762451171875e+03,
                      le:3.2751478254795074e-02 }
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:11, quality:1.3518188476562500e+03,
                      le:5.6501609086990356e-01 }
            -
               depth: 4
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:62, quality:1.1256451416015625e+02,
                      le:7.3948089266195893e-05 }
            -
               depth: 5
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:35, quality:6.2683425903320312e+01,
                      le:9.6349596977233887e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:117, quality:57., le:8.6909867823123932e-02 }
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
                  - { var:5, quality:67., le:4.3625224381685257e-02 }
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
               depth: 4
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.4375227050781250e+03,
                      le:3.7467017769813538e-02 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:16, quality:88., le:7.9926311969757080e-01 }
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
                  - { var:45, quality:1.4400908203125000e+03,
                      le:8.9016832411289215e-02 }
            -
               depth: 6
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:4, quality:1.3974594726562500e+03,
                      le:7.1672493219375610e-01 }
            -
               depth: 7
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:38, quality:3.1960317611694336e+01,
                      le:2.2731354832649231e-01 }
            -
               depth: 8
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:16, quality:28., le:8.8484108448028564e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:9., le:6.7436151206493378e-02 }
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
               value: 5.
               norm_class_idx: 5
            -
               depth: 3
               value: 5.
               norm_class_idx: 5
               splits:
                  - { var:1, quality:130., le:6.7398488521575928e-02 }
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
            -
               depth: 4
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
                  - { var:104, quality:1.1506175537109375e+03,
                      le:1.9508389232214540e-04 }
            -
               depth: 1
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:182, quality:1.2455659179687500e+03,
                      le:3.7728059291839600e-01 }
            -
               depth: 2
               value: 4.
               norm_class_idx: 4
               splits:
                  - { var:5, quality:1.7002239990234375e+03,
                      le:5.7788580656051636e-02 }
            -
               depth: 3
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:5.4246325683593750e+02,
                      le:9.0864658355712891e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:36, quality:3.5373464965820312e+02,
                      le:1.5744285192340612e-03 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:3, quality:1.2703225708007812e+02,
                      le:7.0402312278747559e-01 }
            -
               depth: 6
               value: 3.
               norm_class_idx: 3
               splits:
                  - { var:29, quality:62., le:3.2137253880500793e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 7
               value: 3.
               norm_class_idx: 3
            -
               depth: 6
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:4.3427246093750000e+02,
                      le:4.1275639086961746e-02 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:3.6601315307617188e+02,
                      le:7.4203634262084961e-01 }
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:132, quality:3.5050646972656250e+02,
                      le:8.7108014849945903e-04 }
            -
               depth: 8
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:2.4539199829101562e+02,
                      le:6.1121050268411636e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:85, quality:250., le:2.9622641205787659e-01 }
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
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2250000000000000e+02,
                      le:2.7839863672852516e-02 }
            -
               depth: 9
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:3., le:3.9399671554565430e-01 }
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
            -
               depth: 7
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:12, quality:25., le:9.4611799716949463e-01 }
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
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.1959016418457031e+02,
                      le:9.9032267928123474e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:53, quality:1.1375384521484375e+02,
                      le:5.6323969364166260e-01 }
            -
               depth: 8
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:117., le:8.6165177822113037e-01 }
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
               splits:
                  - { var:20, quality:5., le:9.9930649995803833e-01 }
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
               value: 3.
               norm_class_idx: 3
            -
               depth: 4
               value: 2.
               norm_class_idx: 2
               splits:
                  - { var:20, quality:308., le:4.9913495779037476e-01 }
            -
               depth: 5
               value: 2.
               norm_class_idx: 2
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:14., le:8.8234317302703857e-01 }
            -
               depth: 6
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
                  - { var:35, quality:2097., le:5.5005109310150146e-01 }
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
                  - { var:5, quality:209., le:6.4313165843486786e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 4.
               norm_class_idx: 4
            -
               depth: 1
               value: 3.
               norm_class_idx: 3
