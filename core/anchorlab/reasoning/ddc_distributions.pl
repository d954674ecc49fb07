% Sampling and densities of the DDC distributions (README "Reasoning"), the numbers the particle
% filter draws and weighs by. Random numbers come from SWI-Prolog's generator, seeded with
% ddc_seed/1, so a run repeats. Compiled into anchorlab after the model reader.
%
%   val(V)                      V itself (a point mass)
%   finite([P1:V1, ...])        Vi with probability Pi (normalised)
%   uniform([V1, ...])          each Vi alike
%   gaussian(Mean, Variance)    scalar: a number; or Mean a list of n numbers and Variance the
%                               n x n covariance flattened row by row
%   indepGaussians([(M, C), ...])  independent gaussian/2 draws, values concatenated in a list
%   beta(A, B)                  on [0, 1], A, B > 0
:- module(ddc_distributions, [ddc_seed/1, ddc_stream/1, ddc_random_float/1, ddc_sample/2,
                              ddc_density/3, ddc_lazy_gaussians/0, ddc_condition/7]).

:- use_module(library(lists)).
:- use_module(library(apply)).

%!  ddc_seed(+Seed) is det.
%   Seeds SWI-Prolog's generator, and from its first draw the foreign one of the multivariate
%   gaussian, so that one seed repeats every draw.
ddc_seed(Seed) :-
    set_random(seed(Seed)),
    foreign_seed.

% The multivariate gaussian in C++ (reasoning/ddc_foreign.cpp) when anchorlab registered it,
% else (a plain swipl) in Prolog below. It was half of a filter step in Prolog. The foreign
% predicates fail on malformed arguments, and the Prolog definitions then raise the errors.
:- if(current_predicate(ddc_foreign:ddc_mvn_seed/1)).
foreign_seed :-
    S is random(1 << 62),
    ddc_foreign:ddc_mvn_seed(S).
mvn_sample(Mean, Cov, V) :- ddc_foreign:ddc_mvn_sample(Mean, Cov, V).
mvn_density(Mean, Cov, X, P) :- ddc_foreign:ddc_mvn_density(Mean, Cov, X, P).
ddc_stream(Parts) :- ddc_foreign:ddc_rng_seed(Parts).
ddc_random_float(F) :- ddc_foreign:ddc_random_float(F).
ddc_lazy_gaussians.
ddc_condition(M, S, R, Y, P, M1, S1) :- ddc_foreign:ddc_gauss_condition(M, S, R, Y, P, M1, S1).
:- else.
foreign_seed.
mvn_sample(_, _, _) :- fail.
mvn_density(_, _, _, _) :- fail.
ddc_stream(Parts) :- term_hash(Parts, H), set_random(seed(H)).
ddc_random_float(F) :- F is random_float.
ddc_lazy_gaussians :- fail.
ddc_condition(_, _, _, _, _, _, _) :- fail.
:- endif.

%!  ddc_stream(+Parts) is det.
%   Starts the stream of random numbers named by Parts, a list of integers (the filter's seed,
%   the step, the particle group, the copy): every draw until the next call comes from it, so a
%   group's draws do not depend on which groups were stepped before it, nor on which thread.
%!  ddc_random_float(-F) is det.
%   A uniform draw in [0, 1) from the current stream.
%!  ddc_lazy_gaussians is semidet.
%   True when gaussians may be kept unsampled (the foreign Kalman update is there).
%!  ddc_condition(+M, +S, +R, +Y, -P, -M1, -S1) is semidet.
%   A state N(M, S) observed as Y with noise N(0, R): P the density of Y, N(M1, S1) the
%   posterior (the Kalman update). Fails on malformed arguments.

%!  ddc_sample(+Distribution, -Value) is det.
%   Throws domain_error(ddc_distribution, D) for a malformed distribution.
ddc_sample(val(V), V) :- !.
ddc_sample(finite(Pairs), V) :- !,
    finite_total(Pairs, Total),
    ddc_random_float(R),
    U is R * Total,
    pick(Pairs, U, V).
ddc_sample(uniform(Values), V) :- !,
    must(is_list(Values), uniform(Values)),
    length(Values, N),
    must(N > 0, uniform(Values)),
    ddc_random_float(R),
    I is min(N - 1, floor(R * N)),
    nth0(I, Values, V).
ddc_sample(gaussian(Mean, Var), V) :- number(Mean), !,
    must(number(Var), gaussian(Mean, Var)),
    must(Var >= 0, gaussian(Mean, Var)),
    standard_normal(Z),
    V is Mean + sqrt(Var) * Z.
ddc_sample(gaussian(Mean, Cov), V) :- is_list(Mean), mvn_sample(Mean, Cov, V0), !,
    V = V0.
ddc_sample(gaussian(Mean, Cov), V) :- is_list(Mean), !,
    cholesky_of(Mean, Cov, L),
    normals(Mean, Zs),
    lower_times(L, Zs, LZ),
    add_lists(Mean, LZ, V).
ddc_sample(indepGaussians(Parts), V) :- !,
    must(is_list(Parts), indepGaussians(Parts)),
    maplist([(M, C), X]>>ddc_sample(gaussian(M, C), X), Parts, Xs),
    flatten_values(Xs, V).
ddc_sample(beta(A, B), V) :- !,
    must((number(A), number(B), A > 0, B > 0), beta(A, B)),
    gamma_sample(A, X),
    gamma_sample(B, Y),
    V is X / (X + Y).
ddc_sample(D, _) :-
    throw(error(domain_error(ddc_distribution, D), _)).

%!  ddc_density(+Distribution, +Value, -Density) is det.
%   Probability (discrete) or probability density (continuous) of Value; 0 outside the support.
ddc_density(val(V), X, P) :- !, ( X =@= V -> P = 1.0 ; P = 0.0 ).
ddc_density(finite(Pairs), X, P) :- !,
    finite_total(Pairs, Total),
    aggregate_all(sum(Pi), (member(Pi:Vi, Pairs), Vi =@= X), Sum),
    P is Sum / Total.
ddc_density(uniform(Values), X, P) :- !,
    length(Values, N),
    aggregate_all(count, (member(Vi, Values), Vi =@= X), K),
    P is K / N.
ddc_density(gaussian(Mean, Var), X, P) :- number(Mean), !,
    must(Var > 0, gaussian(Mean, Var)),
    P is exp(-((X - Mean)**2) / (2 * Var)) / sqrt(2 * pi * Var).
ddc_density(gaussian(Mean, Cov), X, P) :- is_list(Mean), mvn_density(Mean, Cov, X, P0), !,
    P = P0.
ddc_density(gaussian(Mean, Cov), X, P) :- is_list(Mean), !,
    cholesky_of(Mean, Cov, L),
    subtract_lists(X, Mean, Diff),
    forward_solve(L, Diff, Y),
    dot_prefix(Y, Y, Quad),
    diagonal(L, Diag),
    product(Diag, 1.0, SqrtDet),
    length(Mean, N),
    P is exp(-Quad / 2) / ((2 * pi) ** (N / 2) * SqrtDet).
ddc_density(indepGaussians(Parts), X, P) :- !,
    split_values(Parts, X, Values),
    foldl([(M, C), Xi, P0, P1]>>(ddc_density(gaussian(M, C), Xi, Pi), P1 is P0 * Pi),
          Parts, Values, 1.0, P).
ddc_density(beta(A, B), X, P) :- !,
    (   X > 0, X < 1
    ->  P is exp((A - 1) * log(X) + (B - 1) * log(1 - X)
                 + lgamma(A + B) - lgamma(A) - lgamma(B))
    ;   P = 0.0
    ).
ddc_density(D, _, _) :-
    throw(error(domain_error(ddc_distribution, D), _)).

must(Goal, D) :- ( call(Goal) -> true ; throw(error(domain_error(ddc_distribution, D), _)) ).

finite_total(Pairs, Total) :-
    must(is_list(Pairs), finite(Pairs)),
    foldl([E, S0, S]>>(must((nonvar(E), E = Pi:_, number(Pi), Pi >= 0), finite(Pairs)),
                       S is S0 + Pi),
          Pairs, 0.0, Total),
    must(Total > 0, finite(Pairs)).

pick([P:V|Rest], U, X) :-
    (   ( U < P ; Rest == [] ) -> X = V
    ;   U1 is U - P, pick(Rest, U1, X)
    ).

% Box-Muller.
standard_normal(Z) :-
    ddc_random_float(R1),
    ddc_random_float(U2),
    U1 is max(R1, 1.0e-300),
    Z is sqrt(-2 * log(U1)) * cos(2 * pi * U2).

% Marsaglia and Tsang's method; shape < 1 through the boost U^(1/shape).
gamma_sample(Shape, X) :-
    (   Shape < 1
    ->  Shape1 is Shape + 1,
        gamma_sample(Shape1, Y),
        ddc_random_float(R),
        U is max(R, 1.0e-300),
        X is Y * U ** (1 / Shape)
    ;   D is Shape - 1 / 3,
        C is 1 / sqrt(9 * D),
        gamma_loop(D, C, X)
    ).
gamma_loop(D, C, X) :-
    standard_normal(Z),
    V0 is 1 + C * Z,
    ddc_random_float(R),
    U is max(R, 1.0e-300),
    (   V0 > 0,
        V is V0 ** 3,
        log(U) < 0.5 * Z * Z + D - D * V + D * log(V)
    ->  X is D * V
    ;   gamma_loop(D, C, X)
    ).

% The lower Cholesky factor of a covariance flattened row by row (n x n for n means).
% Models draw from a handful of covariances thousands of times a step: each factor is computed
% once and kept, keyed by the covariance's hash.
:- dynamic cached_cholesky/3.
cholesky_of(Mean, Cov, L) :-
    ground(Cov),
    term_hash(Cov, Hash),
    cached_cholesky(Hash, Cov0, L0),
    Cov0 == Cov, !,
    length(Mean, N),
    length(L0, N),
    L = L0.
cholesky_of(Mean, Cov, L) :-
    cholesky_factor(Mean, Cov, L),
    (   ground(Cov) -> term_hash(Cov, Hash), assertz(cached_cholesky(Hash, Cov, L)) ; true ).

cholesky_factor(Mean, Cov, L) :-
    length(Mean, N),
    must((is_list(Cov), length(Cov, NN), NN =:= N * N), gaussian(Mean, Cov)),
    rows(Cov, N, Rows),
    (   cholesky(Rows, N, L) -> true ; throw(error(domain_error(ddc_distribution, gaussian(Mean, Cov)), _)) ).

rows([], _, []) :- !.
rows(Flat, N, [Row|Rows]) :- length(Row, N), append(Row, Rest, Flat), rows(Rest, N, Rows).

% L as a list of rows, row i holding L[i][0..i].
cholesky(A, N, L) :- cholesky_rows(0, N, A, [], L).
cholesky_rows(I, N, _, Acc, L) :- I =:= N, !, reverse(Acc, L).
cholesky_rows(I, N, A, Acc, L) :-
    nth0(I, A, ARow),
    reverse(Acc, Done),
    row_entries(0, I, ARow, Done, [], Row),
    I1 is I + 1,
    cholesky_rows(I1, N, A, [Row|Acc], L).
row_entries(J, I, _ARow, _Done, Acc, Row) :-
    J > I, !, reverse(Acc, Row).
row_entries(J, I, ARow, Done, Acc, Row) :-
    nth0(J, ARow, Aij),
    reverse(Acc, Partial),
    (   J =:= I
    ->  foldl([X, S0, S]>>(S is S0 + X * X), Partial, 0.0, S),
        D is Aij - S, D > 0,
        V is sqrt(D)
    ;   nth0(J, Done, LRow),
        dot_prefix(Partial, LRow, S),
        last(LRow, Ljj),
        V is (Aij - S) / Ljj
    ),
    J1 is J + 1,
    row_entries(J1, I, ARow, Done, [V|Acc], Row).

dot_prefix([], _, 0.0).
dot_prefix([X|Xs], [Y|Ys], S) :- dot_prefix(Xs, Ys, S0), S is S0 + X * Y.

% Named helpers, not lambdas, on the sampling path: an autoloaded lambda copies its term on
% every call, which was a third of a filter step.
lower_times([], _, []).
lower_times([Row|Rows], Z, [Y|Ys]) :- dot_prefix(Row, Z, Y), lower_times(Rows, Z, Ys).

normals([], []).
normals([_|Xs], [Z|Zs]) :- standard_normal(Z), normals(Xs, Zs).

add_lists([], [], []).
add_lists([A|As], [B|Bs], [C|Cs]) :- C is A + B, add_lists(As, Bs, Cs).

subtract_lists([], [], []).
subtract_lists([A|As], [B|Bs], [C|Cs]) :- C is A - B, subtract_lists(As, Bs, Cs).

product([], P, P).
product([X|Xs], P0, P) :- P1 is P0 * X, product(Xs, P1, P).

forward_solve(L, B, Y) :- forward_solve(L, B, [], Y).
forward_solve([], [], Acc, Y) :- reverse(Acc, Y).
forward_solve([Row|Rows], [Bi|Bs], Acc, Y) :-
    reverse(Acc, Known),
    dot_prefix(Known, Row, S),
    last(Row, Lii),
    Yi is (Bi - S) / Lii,
    forward_solve(Rows, Bs, [Yi|Acc], Y).

diagonal(L, D) :- maplist(last, L, D).

flatten_values(Xs, V) :- foldl([X, A0, A]>>(is_list(X) -> append(A0, X, A) ; append(A0, [X], A)), Xs, [], V).

% The value list of indepGaussians cut into the parts' dimensions.
split_values([], [], []).
split_values([(M, _)|Parts], X, [Xi|Rest]) :-
    (   is_list(M)
    ->  length(M, K), length(Xi, K), append(Xi, Tail, X)
    ;   X = [Xi|Tail]
    ),
    split_values(Parts, Tail, Rest).
