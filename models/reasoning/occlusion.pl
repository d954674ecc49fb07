% occlusion.pl: what hides an anchor the camera stopped seeing (models/README.md).
% An anchor that vanishes next to objects at least its size is hidden by one of them, chosen
% uniformly among those near enough; occlusion is transitive (what hides the occluder hides
% the anchor); a hand carries what it hides. Holds anchoring.pl.
:- include('anchoring.pl').

% The direct occluder, chosen when the anchor vanishes and kept while it stays hidden. A
% container's content (shell-game.pl) is hidden by the container, not chosen here.
occluder(A):t+1 ~ uniform(Os) <-
    vanished(A), \+ contained(A), occluders_near(A, Os), Os \= [].
occluder(A):t+1 ~ val(O) <- hidden(A):t+1, \+ vanished(A), occluder(A):t ~= O.
contained(_) := fail.

direct_occluder(A, O) := occluder(A):t+1 ~= O.
hidden_by_something(A) := occluder(A):t+1 ~= _.

% occluded_by(A, O): O hides A, directly or through what hides A's occluder.
occluded_by(A, O):t+1 <- direct_occluder(A, O).
occluded_by(A, O):t+1 <- direct_occluder(A, B), occluded_by(B, O):t+1.

% A hand carries what it hides: the hidden anchor moves on the table as the hand moves. Its
% height stays: the hand's seen centre drops as it closes over the object and rises as it lets
% go of it, while the object is carried low and put back down on the table.
pos(A):t+1 ~ gaussian(Q, Cov) <-
    hidden(A):t+1, carrier(A, H), pos(A):t ~= PA,
    ( pos(H):t+1 ~= PH1, pos(H):t ~= PH0 -> shifted_on_table(PA, PH0, PH1, Q) ; Q = PA ),
    carried_cov(Cov).
carrier(A, H) := occluder(A):t+1 ~= H, class_of(H, Class), carrier_class(Class).
moved_while_hidden(A) := carrier(A, _).

% Visible objects near the vanished anchor's last position, not smaller than it.
occluders_near(A, Os) := findall_forward(O, occluder_near(A, O), Os).
occluder_near(A, O) :=
    observation(pos(O)) ~= PO, O \== A, pos(A):t ~= PA, xy_distance(PA, PO, D),
    occlusion_reach(R), D =< R, size_of(A, SA), size_of(O, SO), max_extent(SA, MA),
    max_extent(SO, MO), MO >= 0.8 * MA.

occlusion_reach(0.15).         % metres on the table
carrier_class(hand).

% [X, Y, Z] moved in x and y as the carrier moved from [X0, Y0, _] to [X1, Y1, _].
shifted_on_table([X, Y, Z], [X0, Y0, _], [X1, Y1, _], [QX, QY, Z]) :-
    QX is X + X1 - X0, QY is Y + Y1 - Y0.
