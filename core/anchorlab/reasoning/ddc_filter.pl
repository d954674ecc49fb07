% The DDC particle filter over a model read by ddc_model (README "Reasoning"). Each particle
% is a weight and a state: an assoc from ground random-variable terms to values (true for the
% facts of deterministic clauses). A step samples every variable at t+1 that a transition clause
% defines, weighs each particle by the densities of the evidence, normalises, and resamples
% systematically when the effective sample size falls under a threshold.
:- module(ddc_filter, [ddc_init/3, ddc_step/3, ddc_query/3, ddc_ess/2,
                       ddc_particle_numbers/4, ddc_relations/3]).

:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(apply)).
% Loaded from text after these two, so they are imported by name, not by file.
:- import(ddc_model:ddc_clause/6).
:- import(ddc_distributions:ddc_seed/1).
:- import(ddc_distributions:ddc_sample/2).
:- import(ddc_distributions:ddc_density/3).

:- op(700, xfx, ~).
:- op(700, xfx, ~=).

%!  ddc_init(+Model, +Particles, +Seed) is det.
%   Particles empty particles of equal weight; the random generator seeded with Seed.
ddc_init(Model, N, Seed) :-
    ddc_seed(Seed),
    empty_assoc(Empty),
    W is 1 / N,
    length(Ps, N),
    maplist(=(W-Empty), Ps),
    nb_setval(Model, filter(Ps, 0)).

%!  ddc_ess(+Model, -ESS) is det.
ddc_ess(Model, ESS) :-
    nb_getval(Model, filter(Ps, _)),
    sum_squared_weights(Ps, 0.0, S),
    ESS is 1 / S.

%!  ddc_step(+Model, +Evidence, +Options) is det.
%   Evidence: a list of observation(Term) ~= Value. Options: resample_below(F) (fraction of the
%   particle count, default 0.5).
ddc_step(Model, Evidence, Options) :-
    option_value(Options, resample_below(Fraction), 0.5),
    nb_getval(Model, filter(Ps, T)),
    maplist(step_particle(Model, Evidence), Ps, Weighted),
    normalise(Weighted, Normal),
    length(Normal, N),
    sum_squared_weights(Normal, 0.0, Sq),
    ESS is 1 / Sq,
    (   ESS < Fraction * N
    ->  systematic_resample(Normal, Next)
    ;   Next = Normal
    ),
    T1 is T + 1,
    nb_setval(Model, filter(Next, T1)).

option_value(Options, Option, Default) :-
    (   memberchk(Option, Options) -> true ; arg(1, Option, Default) ).

% One particle: the next state, and its weight times the likelihood of the evidence.
step_particle(Model, Evidence, W-Now, W1-Next) :-
    % Static variables keep their values; the evidence is given at t+1.
    assoc_to_list(Now, NowList),
    statics(NowList, Statics),
    list_to_assoc(Statics, Kept),
    give_evidence(Evidence, Kept, Given),
    nb_setval(ddc_context, context(Model, Now, Given)),
    forall(ddc_clause(Model, Kind, Head, _, _, _),
           ( memberchk(Kind, [transition, transition_det]), Head \= observation(_)
           -> forall(define_next(Model, Head), true)
           ;  true )),
    nb_getval(ddc_context, context(_, _, Next0)),
    foldl(likelihood(Model), Evidence, W, W1),
    remove_observations(Next0, Next).

remove_observations(A0, A) :-
    assoc_to_list(A0, L0),
    without_observations(L0, L),
    list_to_assoc(L, A).

% Named helpers, not lambdas, on the per-particle path: an autoloaded lambda copies its term
% on every call.
statics([], []).
statics([K-V|Rest], Out) :-
    ( K = static(_) -> Out = [K-V|Out1] ; Out = Out1 ),
    statics(Rest, Out1).

without_observations([], []).
without_observations([K-V|Rest], Out) :-
    ( K = observation(_) -> Out = Out1 ; Out = [K-V|Out1] ),
    without_observations(Rest, Out1).

give_evidence([], A, A).
give_evidence([(observation(O) ~= V)|Rest], A0, A) :-
    put_assoc(observation(O), A0, V, A1),
    give_evidence(Rest, A1, A).

sum_weights([], S, S).
sum_weights([W-_|Rest], S0, S) :- S1 is S0 + W, sum_weights(Rest, S1, S).

sum_squared_weights([], S, S).
sum_squared_weights([W-_|Rest], S0, S) :- S1 is S0 + W * W, sum_squared_weights(Rest, S1, S).

scale_weights([], _, []).
scale_weights([W-S|Rest], Total, [W1-S|Out]) :- W1 is W / Total, scale_weights(Rest, Total, Out).

set_weights([], _, []).
set_weights([_-S|Rest], W, [W-S|Out]) :- set_weights(Rest, W, Out).

likelihood(Model, (observation(O) ~= V), W0, W) :-
    (   clause_for(Model, observation(O), Dist, Body), holds(Model, Body)
    ->  ddc_density(Dist, V, P),
        W is W0 * P
    ;   W = W0  % no clause defines this observation here: it says nothing of the particle
    ).

clause_for(Model, Head, Dist, Body) :-
    ddc_clause(Model, Kind, Head, Dist, Body, _),
    memberchk(Kind, [transition, transition_det]).

% Every ground instance of Head whose clause body holds gets its value at t+1.
define_next(Model, Head) :-
    clause_for(Model, Head, Dist, Body),
    holds(Model, Body),
    ground(Head),
    ensure_next(Model, Head, Dist).

ensure_next(_Model, Head, Dist) :-
    nb_getval(ddc_context, context(M, Now, Next)),
    (   get_assoc(Head, Next, _)
    ->  true
    ;   ( Dist == none -> Value = true ; ddc_sample(Dist, Value) ),
        put_assoc(Head, Next, Value, Next1),
        nb_setval(ddc_context, context(M, Now, Next1))
    ).

% The value of Head at t+1: sampled now if a clause defines it and it is not sampled yet.
next_value(Model, Head, Value) :-
    nb_getval(ddc_context, context(_, _, Next)),
    (   ground(Head), get_assoc(Head, Next, Value0)
    ->  Value = Value0
    ;   ground(Head)
    ->  once(( clause_for(Model, Head, Dist, Body), holds(Model, Body) )),
        ensure_next(Model, Head, Dist),
        nb_getval(ddc_context, context(_, _, Next1)),
        get_assoc(Head, Next1, Value)
    ;   forall(define_next(Model, Head), true),
        nb_getval(ddc_context, context(_, _, Next2)),
        gen_assoc(Head, Next2, Value)
    ).

now_value(Head, Value) :-
    nb_getval(ddc_context, context(_, Now, _)),
    (   ground(Head) -> get_assoc(Head, Now, Value) ; gen_assoc(Head, Now, Value) ).

%!  holds(+Model, +Body) is nondet.
%   Body evaluated in the particle of ddc_context.
holds(_, true) :- !.
holds(M, (A, B)) :- !, holds(M, A), holds(M, B).
holds(M, (A ; B)) :- !, ( holds(M, A) ; holds(M, B) ).
holds(M, (C -> T ; E)) :- !, ( holds(M, C) -> holds(M, T) ; holds(M, E) ).
holds(M, \+ A) :- !, \+ holds(M, A).
holds(M, findall_forward(T, G, L)) :- !, findall(T, holds(M, G), L).
holds(M, (X:(t+1) ~= V)) :- !, next_value(M, X, V).
holds(_, (X:t ~= V)) :- !, now_value(X, V).
holds(_, (current(X) ~= V)) :- !, now_value(X, V).
holds(M, X:(t+1)) :- !, next_value(M, X, true).
holds(_, X:t) :- !, now_value(X, true).
holds(_, (observation(O) ~= V)) :- !,
    nb_getval(ddc_context, context(_, _, Next)),
    (   ground(O) -> get_assoc(observation(O), Next, V) ; gen_assoc(observation(O), Next, V) ).
holds(M, (X ~= V)) :- !, static_value(M, X, V).
holds(M, G) :- \+ \+ ddc_clause(M, static_det, G, _, _, _), !,
    ddc_clause(M, static_det, G, none, Body, _),
    holds(M, Body).
holds(M, G) :- call(M:G).

% A static random variable, sampled once per particle, kept under static(X) in its state.
static_value(M, X, V) :-
    nb_getval(ddc_context, context(Model, Now, Next)),
    (   get_assoc(static(X), Now, V0) -> V = V0
    ;   get_assoc(static(X), Next, V0) -> V = V0
    ;   ddc_clause(M, static, X, Dist, Body, _), holds(M, Body)
    ->  ddc_sample(Dist, V0),
        put_assoc(static(X), Next, V0, Next1),
        nb_setval(ddc_context, context(Model, Now, Next1)),
        V = V0
    ).

normalise(Ps, Normal) :-
    sum_weights(Ps, 0.0, Total),
    (   Total > 0
    ->  scale_weights(Ps, Total, Normal)
    ;   length(Ps, N), W1 is 1 / N,  % every particle impossible: start again from the prior
        set_weights(Ps, W1, Normal)
    ).

% One uniform offset, N equally spaced pointers into the cumulative weights.
systematic_resample(Ps, Out) :-
    length(Ps, N),
    U0 is random_float / N,
    W is 1 / N,
    resample(Ps, 0.0, U0, N, W, Out).
resample(_, _, _, 0, _, []) :- !.
resample([Wi-S|Rest], Cum, U, K, W, Out) :-
    Cum1 is Cum + Wi,
    (   ( U < Cum1 ; Rest == [] )
    ->  Out = [W-S|Out1],
        U1 is U + W,
        K1 is K - 1,
        resample([Wi-S|Rest], Cum, U1, K1, W, Out1)
    ;   resample(Rest, Cum1, U, K, W, Out)
    ).

%!  ddc_query(+Model, +Goal, -Answers) is det.
%   Answers: Instance-Probability for each distinct instance of Goal true in the current
%   particles, its probability the weight of the particles where it holds.
ddc_query(Model, Goal, Answers) :-
    nb_getval(Model, filter(Ps, _)),
    empty_assoc(Empty),
    findall(Goal-W,
            ( member(W-S, Ps),
              nb_setval(ddc_context, context(Model, S, Empty)),
              query_holds(Model, Goal) ),
            Pairs),
    msort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Grouped),
    maplist([G-Ws, G-P]>>sum_list(Ws, P), Grouped, Answers).

query_holds(M, current(X) ~= V) :- !, holds(M, (X:t ~= V)).
query_holds(M, current(G)) :- !, holds(M, G:t).
query_holds(M, (X ~= V)) :- !, holds(M, (X:t ~= V)).
query_holds(M, G) :- \+ \+ ddc_clause(M, static_det, G, _, _, _), !, holds(M, G).
query_holds(M, G) :- holds(M, G:t).

%!  ddc_relations(+Model, +Subject, -Answers) is det.
%   Answers: Fact-Probability for every binary fact Name(Subject, Other) true in the current
%   particles (under('block-3', 'cup-2'), occluded_by(...), any relation a model defines), most
%   probable first.
ddc_relations(Model, Subject, Answers) :-
    nb_getval(Model, filter(Ps, _)),
    findall(Fact-W,
            ( member(W-S, Ps),
              gen_assoc(Fact, S, true),
              compound(Fact), compound_name_arity(Fact, _, 2), arg(1, Fact, Subject) ),
            Pairs),
    msort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Grouped),
    findall(P-F, ( member(F-Ws, Grouped), sum_list(Ws, P) ), ByP),
    sort(1, @>=, ByP, Desc),
    findall(F-P, member(P-F, Desc), Answers).

%!  ddc_particle_numbers(+Model, +Variables, +Arity, -Flat) is det.
%   For each particle its weight, then for each random variable of Variables its current value
%   as Arity numbers (a number, or a list of Arity numbers); nan for each number of a variable
%   the particle does not define or holds no such value for. The coupling reads positions of
%   tracked anchors this way, one call per frame.
ddc_particle_numbers(Model, Variables, Arity, Flat) :-
    nb_getval(Model, filter(Ps, _)),
    particle_numbers(Ps, Variables, Arity, Flat).

particle_numbers([], _, _, []).
particle_numbers([W-S|Rest], Variables, Arity, [W|Out]) :-
    variable_numbers(Variables, S, Arity, Out, Tail),
    particle_numbers(Rest, Variables, Arity, Tail).

variable_numbers([], _, _, Tail, Tail).
variable_numbers([X|Xs], S, Arity, Out, Tail) :-
    (   get_assoc(X, S, V), value_numbers(V, Arity, Ns)
    ->  true
    ;   Nan is nan, length(Ns, Arity), maplist(=(Nan), Ns)
    ),
    append(Ns, Mid, Out),
    variable_numbers(Xs, S, Arity, Mid, Tail).

value_numbers(V, 1, [V]) :- number(V), !.
value_numbers(V, Arity, V) :- is_list(V), length(V, Arity), maplist(number, V).
