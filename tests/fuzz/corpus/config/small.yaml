training:
  svm_nu: 0.2
