% anchoring.pl: the temporary world model's base (models/README.md, "Reasoning models").
% The paper's initial belief and observation model, for the anchors anchorlab feeds in.
%
% Evidence, each frame (core/anchorlab/pipeline/ddc_reasoner.cpp):
%   observation(pos(A)) ~= [X, Y, Z]                         anchor A observed here (metres)
%   observation(attributes(A)) ~= attributes(Class, Colour, [SX, SY, SZ])
%   observation(unseen(A)) ~= true                           anchor A known, not observed
%   observation(clock) ~= T                                  the frame's stream time (s)
% Beliefs the coupling reads back: pos(A) for the position of every anchor not observed, and
% every binary fact about it (here: none; see occlusion.pl and shell-game.pl).

% What the anchor is: copied from the newest observation, kept while unseen.
attributes(A):t+1 ~ val(V) <- observation(attributes(A)) ~= V.
% Only while the filter still places it: a forgotten anchor's attributes go with it, or every
% anchor ever seen would stay in every particle and each step grow slower (found by the soak).
attributes(A):t+1 ~ val(V) <-
    attributes(A):t ~= V, \+ observation(attributes(A)) ~= _, pos(A):t ~= _.

% Initial belief and re-observation: an observed anchor is where it is seen, within the
% camera's noise. The anchoring system already decided which anchor the percept is, so the
% observation fixes the position instead of weighing a prediction: weighing every visible
% object each frame would only add noise to the weights of hypotheses about hidden ones.
pos(A):t+1 ~ gaussian(P, Cov) <- observation(pos(A)) ~= P, observed_cov(Cov).

% Hidden: a known anchor the camera does not see this frame.
% Not for ever, whatever hides it: after give_up_after/1 seconds an anchor is let go even
% under a cup or behind an occluder, so the filter's work stays bounded over a long session (in
% the soak's hour of games, each game's objects were "behind" the next game's cups and piled
% up). The anchor stays in the permanent world model; the matcher can still re-acquire it.
hidden(A):t+1 <- observation(unseen(A)) ~= true, pos(A):t ~= _, \+ hidden_too_long(A).
hidden_too_long(A) :=
    hidden_since(A):t ~= T0, observation(clock) ~= T, give_up_after(Max), T - T0 > Max.

% Where the anchor was seen last: the observation, kept while it is hidden. The models read it,
% and place_of/2, where they mean where the camera saw something: reading pos/1 itself would
% sample the gaussian the filter keeps for it (README "Reasoning", lazy gaussians), and a
% particle that samples cannot share its step with the particles equal to it.
seen_at(A):t+1 ~ val(P) <- observation(pos(A)) ~= P.
seen_at(A):t+1 ~ val(P) <- hidden(A):t+1, seen_at(A):t ~= P.
% Where an anchor is at t+1: where it is seen, else where it is believed to be.
place_of(A, P) := ( observation(pos(A)) ~= P0 -> P = P0 ; pos(A):t+1 ~= P ).

% A hidden anchor that nothing moves stays where it was, a little less certain each frame.
% occlusion.pl and shell-game.pl add what moves a hidden anchor, each with a clause of
% moved_while_hidden/1, so the clauses for pos/1 exclude each other.
% Unless something hides it, the belief is let go after a while (the object has left, say):
% no pos/1, and the anchor is lost rather than tracked forever.
pos(A):t+1 ~ gaussian(P, Cov) <-
    hidden(A):t+1, \+ moved_while_hidden(A), \+ forgotten(A), pos(A):t ~= P, still_cov(Cov).
moved_while_hidden(_) := fail.
hidden_by_something(_) := fail.
forgotten(A) :=
    \+ hidden_by_something(A), hidden_since(A):t+1 ~= T0, observation(clock) ~= T,
    forget_after(Max), T - T0 > Max.

% The stream time the anchor was last seen before it was hidden. In seconds, not frames: a
% system that falls behind takes fewer frames a second, and counting frames it would forget
% ever later, hold ever more anchors, and fall further behind (found by the soak).
hidden_since(A):t+1 ~ val(T) <-
    hidden(A):t+1, ( hidden_since(A):t ~= T0 -> T = T0 ; observation(clock) ~= T ).
forget_after(5.0).             % seconds
give_up_after(120.0).          % seconds

% Observation model: a reappearing anchor weighs each particle by how near the particle
% believed it to be. Visible anchors give no weight (see pos/1 above).
observation(pos(A)):t+1 ~ gaussian(P, Cov) <- hidden(A):t, pos(A):t ~= P, reappear_cov(Cov).

% Noise, as 3 x 3 covariances flattened row by row (m^2).
observed_cov([1.0e-4, 0, 0, 0, 1.0e-4, 0, 0, 0, 1.0e-4]).     % 1 cm
% Hidden objects drift 1.5 mm a frame on the table (1 mm in z): 1.2 cm after 2 s at 30 Hz. A
% broader cloud would lower the particle similarity of a reappearance that the mean predicts
% well (models/README.md).
still_cov([2.25e-6, 0, 0, 0, 2.25e-6, 0, 0, 0, 1.0e-6]).
carried_cov([2.25e-6, 0, 0, 0, 2.25e-6, 0, 0, 0, 1.0e-6]).
% A hidden anchor that follows what is seen of its holder: the seen position's noise plus the
% drift. (The positions of seen objects were once sampled into every particle, and a held
% anchor inherited that spread; it is now kept unsampled, so the spread is written here: under
% a cup, the cup's 1 cm; in a hand, its offset from two seen positions of the hand and its own,
% 1.7 cm.)
held_cov([1.0225e-4, 0, 0, 0, 1.0225e-4, 0, 0, 0, 1.01e-4]).
hand_held_cov([3.0225e-4, 0, 0, 0, 3.0225e-4, 0, 0, 0, 1.01e-4]).
reappear_cov([2.5e-3, 0, 0, 0, 2.5e-3, 0, 0, 0, 2.5e-3]).     % 5 cm

% Helpers over the attributes.
class_of(A, Class) := attributes(A):t+1 ~= attributes(Class, _, _).
size_of(A, Size) := attributes(A):t+1 ~= attributes(_, _, Size).
vanished(A) := hidden(A):t+1, \+ hidden(A):t.

% Distance on the table (x, y), metres.
xy_distance([X1, Y1|_], [X2, Y2|_], D) :- D is sqrt((X1 - X2) ** 2 + (Y1 - Y2) ** 2).
max_extent([SX, SY, SZ], M) :- M is max(SX, max(SY, SZ)).
% occlusion.pl: what hides an anchor the camera stopped seeing (models/README.md).
% An anchor that vanishes next to objects at least its size is hidden by one of them, chosen
% uniformly among those near enough; occlusion is transitive (what hides the occluder hides
% the anchor); a hand carries what it hides. Holds anchoring.pl.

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
% shell-game.pl: containers (models/README.md). A small object that vanishes near containers
% is under one of them, chosen uniformly among those near enough, and moves with it; a lifted
% container that shows nothing makes "under it" unlikely. Holds occlusion.pl and anchoring.pl.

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
