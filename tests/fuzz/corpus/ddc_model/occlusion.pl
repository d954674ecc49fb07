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

% A hand carries what it hides: the hidden anchor moves on the table as the hand moves, keeping
% the offset from the hand it had when it vanished. Its height stays: the hand's seen centre
% drops as it closes over the object and rises as it lets go of it, while the object is carried
% low and put back down on the table.
carry_offset(A):t+1 ~ val(D) <-
    vanished(A), carrier(A, H), seen_at(A):t ~= PA, hand_was(H, PH), table_offset(PA, PH, D).
carry_offset(A):t+1 ~ val(D) <- hidden(A):t+1, \+ vanished(A), carry_offset(A):t ~= D.
pos(A):t+1 ~ gaussian(Q, Cov) <-
    hidden(A):t+1, carrier(A, H), carry_offset(A):t+1 ~= D, place_of(H, PH),
    seen_at(A):t ~= [_, _, Z], offset_on_table(PH, D, Z, Q), hand_held_cov(Cov).
hand_was(H, P) := ( seen_at(H):t ~= P0 -> P = P0 ; place_of(H, P) ).
carrier(A, H) := occluder(A):t+1 ~= H, class_of(H, Class), carrier_class(Class).
moved_while_hidden(A) := carrier(A, _).

% Visible objects near the vanished anchor's last position, not smaller than it.
occluders_near(A, Os) := findall_forward(O, occluder_near(A, O), Os).
occluder_near(A, O) :=
    observation(pos(O)) ~= PO, O \== A, seen_at(A):t ~= PA, xy_distance(PA, PO, D),
    occlusion_reach(R), D =< R, size_of(A, SA), size_of(O, SO), max_extent(SA, MA),
    max_extent(SO, MO), MO >= 0.8 * MA.

occlusion_reach(0.15).         % metres on the table
carrier_class(hand).

% The offset [DX, DY] on the table from [X0, Y0, _] to [X, Y, _], and the point at height Z that
% offset from [X1, Y1, _].
table_offset([X, Y, _], [X0, Y0, _], [DX, DY]) :- DX is X - X0, DY is Y - Y0.
offset_on_table([X1, Y1, _], [DX, DY], Z, [QX, QY, Z]) :- QX is X1 + DX, QY is Y1 + DY.
