builtin(close_to(_, _)).
close_to(A, B) :- abs(A - B) < 0.1.
container(cup_a).
colour(X) ~ finite([0.5:red, 0.5:blue]) := container(X).
size(X) ~ gaussian(0.09, 0.0001).
empty(X) := container(X), \+ under(_, X):t ~= true.
