pos(O):t+1 ~ weird(3) <- true.
broken(:- .
fine ~ val(1).
late(X):t ~ val(1) <- true.
