% shell-game.pl: containers (models/README.md). A small object that vanishes near containers
% is under one of them, chosen uniformly among those near enough, and moves with it; a lifted
% container that shows nothing makes "under it" unlikely. Holds occlusion.pl and anchoring.pl.
:- include('occlusion.pl').

container(A):t+1 ~ uniform(Cs) <- vanished(A), containers_near(A, Cs), Cs \= [].
container(A):t+1 ~ val(C) <- hidden(A):t+1, \+ vanished(A), container(A):t ~= C.
contained(A) := container(A):t+1 ~= _.
hidden_by_something(A) := contained(A).
direct_occluder(A, C) := container(A):t+1 ~= C.

under(A, C):t+1 <- container(A):t+1 ~= C.

% On the table under the container, wherever the container goes.
pos(A):t+1 ~ gaussian([X, Y, Z], Cov) <-
    hidden(A):t+1, container(A):t+1 ~= C, place_of(C, [X, Y, _]), seen_at(A):t ~= [_, _, Z],
    held_cov(Cov).
moved_while_hidden(A) := contained(A).

% Observation model: the container lifted clear of the object and the object still unseen.
observation(unseen(A)):t+1 ~ finite([0.05:true, 0.95:false]) <-
    container(A):t ~= C, place_of(C, [_, _, ZC]), seen_at(A):t ~= [_, _, ZA], lift_clear(H),
    ZC - ZA > H.

containers_near(A, Cs) := findall_forward(C, container_near(A, C), Cs).
container_near(A, C) :=
    observation(pos(C)) ~= PC, C \== A, class_of(C, Class), container_class(Class),
    seen_at(A):t ~= PA, xy_distance(PA, PC, D), container_reach(R), D =< R, size_of(A, SA),
    size_of(C, SC), max_extent(SA, MA), max_extent(SC, MC), MA < MC.

container_class(cup).
container_reach(0.1).          % metres on the table
lift_clear(0.1).               % metres
