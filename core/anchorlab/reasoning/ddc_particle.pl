% One particle of the DDC filter (README "Reasoning"): its next state and the likelihood of the
% evidence, evaluated through the clauses ddc_compile made of the model. ddc_filter steps the
% population of particles with this. Compiled into anchorlab after ddc_compile.
%
% A state is an assoc from ground random-variable terms to values (true for the facts of
% deterministic clauses). A gaussian is kept unsampled in it, as '$g'(Mean, Cov), while only
% its mean matters (lazy gaussians, as dcpf's backward(lazy) inference intends):
% - a clause whose gaussian has a kept gaussian X as its mean, gaussian(X, Q) with X read by
%   that clause alone, gets the composed gaussian N(M, S + Q) (exact for X + noise);
% - an observation whose gaussian has a kept gaussian as its mean weighs the particle by the
%   marginal density N(Y; M, S + R) and conditions the gaussian on Y (the Kalman update);
% - any other read samples it once, and the particle then holds that value (a second
%   composition from one X samples X first, so that the two stay correlated as they must).
% So a particle whose step samples nothing draws no random number: ddc_filter then steps one
% copy of a group of equal particles for all of them.
:- module(ddc_particle, [ddc_step_state/6, ddc_query_state/4, ddc_state_value/3]).

:- use_module(library(assoc)).
:- use_module(library(lists)).
:- import(ddc_distributions:ddc_sample/2).
:- import(ddc_distributions:ddc_density/3).
:- import(ddc_distributions:ddc_lazy_gaussians/0).
:- import(ddc_distributions:ddc_condition/7).

:- op(700, xfx, ~).
:- op(700, xfx, ~=).

%!  ddc_step_state(+Step, +EvCache, +Now, -Next, -Likelihood, -Draws) is det.
%   Step = step(Model, Patterns, Evidence, EvAssoc, Keeps): the state at t+1 of the particle in
%   state Now, the likelihood of the evidence in it, and how many random numbers it drew (0:
%   the step is a function of Now and the evidence alone).
% The evaluation context ctx(Model, Now, Next, Kept, Evidence, Gen, Memo, EvCache) is passed
% down, not a global: Now is the particle's state at t; Next a trie of what is sampled at t+1
% (non-backtrackable, each write copies only the new entry); Kept the assoc whose static(_)
% entries the state keeps (Now), Evidence the step's observations. The state at t+1 is Kept's
% statics, the evidence and the trie, without the observations. Gen = gen(Writes, Draws)
% counts the writes to Next and the random draws; Memo (a trie) remembers evaluations that
% wrote nothing (see define_all/2), the kept gaussians at t this step sampled or conditioned
% (now(X)) and composed (composed(X)); EvCache (a trie, one a step and thread) the evidence's
% answers to partly bound reads (evidence_range/3).
ddc_step_state(step(Model, Patterns, Evidence, Ev, Keeps), EvCache, Now, Next, L, Draws) :-
    trie_new(Trie),
    trie_new(Memo),
    Gen = gen(0, 0),
    Ctx = ctx(Model, Now, Trie, Now, Ev, Gen, Memo, EvCache),
    define_patterns(Patterns, Ctx),
    likelihoods(Evidence, Ctx, 1.0, L),
    % What the likelihoods' bodies sample is not part of the state (as before).
    findall(K-V, trie_gen(Trie, K, V), Defined0),
    (   trie_gen(Trie, observation(_), _)
    ->  without_observations(Defined0, Defined)
    ;   Defined = Defined0
    ),
    arg(2, Gen, Draws),
    trie_destroy(Memo),
    trie_destroy(Trie),
    next_state(Keeps, Now, Defined, Next).

%!  ddc_query_state(+Model, +State, +Goal, +Gen) is nondet.
%   Goal holds in State (seen at t, with an empty t+1: nothing kept, no evidence). Kept
%   gaussians the query reads are sampled from the current stream; Gen, gen(0, 0) when
%   called, counts the writes and the draws (arg 2) the query made.
ddc_query_state(Model, S, Goal, Gen) :-
    empty_assoc(Empty),
    trie_new(Trie),
    trie_new(Memo),
    trie_new(EvCache),
    query_holds(Goal, ctx(Model, S, Trie, Empty, Empty, Gen, Memo, EvCache)).

%!  ddc_state_value(+State, +Key, -Numbers) is semidet.
%   Key's value in State, a kept gaussian sampled from the current stream.
ddc_state_value(S, Key, V) :-
    get_assoc(Key, S, V0),
    (   V0 = '$g'(M, C) -> ddc_sample(gaussian(M, C), V) ; V = V0 ).

define_patterns([], _).
define_patterns([Head|Heads], Ctx) :-
    define_all(Ctx, Head),
    define_patterns(Heads, Ctx).

% forall(define_next(Ctx, Head), true), run again each time a body reads a non-ground t+1
% variable. An evaluation that wrote nothing to Next read one unchanged state throughout, so
% running it again on the same state (the write count unchanged since) does exactly the same,
% writes nothing and draws no random number: it is skipped (models read non-ground t+1
% variables from many bodies, which re-ran whole clause groups per particle).
define_all(Ctx, Head) :-
    Ctx = ctx(_, _, _, _, _, Gen, Memo, _),
    arg(1, Gen, G0),
    (   trie_lookup(Memo, all(Head), G0)
    ->  true
    ;   forall(define_next(Ctx, Head), true),
        (   arg(1, Gen, G0)
        ->  trie_update(Memo, all(Head), G0)
        ;   true
        )
    ).

% Writes Key's value at t+1 and counts the write.
put_next(Ctx, Key, Value) :-
    Ctx = ctx(_, _, Trie, _, _, Gen, _, _),
    trie_insert(Trie, Key, Value),
    arg(1, Gen, G0),
    G is G0 + 1,
    nb_setarg(1, Gen, G).

% Statics are kept only if the model can have any: the walk over the whole old state was a
% tenth of a step.
next_state(Keeps, Now, Defined, Next) :-
    (   Keeps == true
    ->  assoc_to_list(Now, NowList),
        statics(NowList, Statics),
        append(Statics, Defined, All)
    ;   All = Defined
    ),
    msort(All, Sorted),
    list_to_assoc(Sorted, Next).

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

likelihoods([], _, W, W).
likelihoods([E|Es], Ctx, W0, W) :-
    likelihood(E, Ctx, W0, W1),
    likelihoods(Es, Ctx, W1, W).

likelihood((observation(O) ~= V), Ctx, W0, W) :-
    arg(1, Ctx, Model),
    (   Model:'$ddc_trans_goal'(observation(O), Dist, Ctx)
    ->  observation_density(Ctx, Dist, V, P),
        W is W0 * P
    ;   W = W0  % no clause defines this observation here: it says nothing of the particle
    ).

% A gaussian observation of a kept gaussian: its marginal density, and the Kalman update of
% the gaussian it observes.
observation_density(Ctx, gaussian(Mean, R), Y, P) :-
    nonvar(Mean), Mean = '$lz'(Where, M, S), !,
    (   ddc_condition(M, S, R, Y, P0, M1, S1)
    ->  P = P0,
        conditioned(Ctx, Where, M1, S1)
    ;   materialized(Ctx, Where, '$g'(M, S), X),
        ddc_density(gaussian(X, R), Y, P)
    ).
observation_density(_, Dist, Y, P) :-
    ddc_density(Dist, Y, P).

conditioned(Ctx, next(Key), M1, S1) :-
    arg(3, Ctx, Trie),
    trie_update(Trie, Key, '$g'(M1, S1)),
    wrote(Ctx).
conditioned(Ctx, now(Key), M1, S1) :-
    Ctx = ctx(_, _, Trie, _, _, _, Memo, _),
    trie_update(Memo, now(Key), '$g'(M1, S1)),
    (   trie_lookup(Memo, composed(Key), Child-Q),
        trie_lookup(Trie, Child, '$g'(_, _))
    ->  add_covariances(S1, Q, SC),
        trie_update(Trie, Child, '$g'(M1, SC))
    ;   true
    ),
    wrote(Ctx).

% Every ground instance of Head whose clause body holds gets its value at t+1.
define_next(Ctx, Head) :-
    arg(1, Ctx, Model),
    Model:'$ddc_trans_goal'(Head, Dist, Ctx),
    ground(Head),
    ensure_next(Ctx, Head, Dist).

ensure_next(Ctx, Head, Dist) :-
    (   next_entry(Ctx, Head, _)
    ->  true
    ;   next_sample(Ctx, Head, Dist, Value),
        put_next(Ctx, Head, Value)
    ).

next_sample(_, _, none, true) :- !.
next_sample(_, _, val(V), V) :- !.
next_sample(Ctx, Head, gaussian(Mean, Cov), Value) :-
    ddc_lazy_gaussians, !,
    lazy_gaussian(Ctx, Head, Mean, Cov, Value).
next_sample(Ctx, _, Dist, Value) :-
    ddc_sample(Dist, Value),
    drew(Ctx).

% gaussian(Mean, Cov) kept unsampled as '$g'(M, S).
lazy_gaussian(Ctx, Head, Mean, Cov, Value) :-
    (   nonvar(Mean), Mean = '$lz'(now(X), M, S)
    ->  arg(7, Ctx, Memo),
        (   trie_lookup(Memo, composed(X), _)
        ->  materialized(Ctx, now(X), '$g'(M, S), V),
            kept_gaussian(V, Cov, Value)
        ;   add_covariances(S, Cov, SC),
            kept_gaussian(M, SC, Value),
            trie_insert(Memo, composed(X), Head-Cov)
        )
    ;   nonvar(Mean), Mean = '$lz'(Where, M, S)
    ->  materialized(Ctx, Where, '$g'(M, S), V),
        kept_gaussian(V, Cov, Value)
    ;   kept_gaussian(Mean, Cov, Value)
    ).

% '$g'(M, S), once ddc_sample/2 would accept gaussian(M, S) (its errors, raised now).
kept_gaussian(M, S, '$g'(M, S)) :-
    (   number(M), number(S), S >= 0
    ->  true
    ;   is_list(M), ddc_density(gaussian(M, S), M, _)
    ->  true
    ;   ddc_sample(gaussian(M, S), _)
    ).

add_covariances(A, B, C) :-
    (   number(A), number(B) -> C is A + B
    ;   add_lists(A, B, C)
    ).

add_lists([], [], []).
add_lists([A|As], [B|Bs], [C|Cs]) :- C is A + B, add_lists(As, Bs, Cs).

% The value of the kept gaussian at Where (now(Key) at t, next(Key) at t+1), sampled once: a
% gaussian composed from it is re-based on the sample.
materialized(Ctx, now(Key), G0, V) :-
    Ctx = ctx(_, _, Trie, _, _, _, Memo, _),
    (   trie_lookup(Memo, now(Key), E) -> true ; E = G0 ),
    (   E = v(V0)
    ->  V = V0
    ;   E = '$g'(M, S),
        ddc_sample(gaussian(M, S), V),
        drew(Ctx),
        trie_update(Memo, now(Key), v(V)),
        (   trie_lookup(Memo, composed(Key), Child-Q),
            trie_lookup(Trie, Child, '$g'(_, _))
        ->  trie_update(Trie, Child, '$g'(V, Q))
        ;   true
        ),
        wrote(Ctx)
    ).
materialized(Ctx, next(Key), '$g'(M, S), V) :-
    ddc_sample(gaussian(M, S), V),
    drew(Ctx),
    arg(3, Ctx, Trie),
    trie_update(Trie, Key, V),
    wrote(Ctx).

drew(Ctx) :-
    arg(6, Ctx, Gen),
    arg(2, Gen, D0),
    D is D0 + 1,
    nb_setarg(2, Gen, D).

wrote(Ctx) :-
    arg(6, Ctx, Gen),
    arg(1, Gen, W0),
    W is W0 + 1,
    nb_setarg(1, Gen, W).

% The value of ground Key at t+1 if it has one: sampled, given as evidence, or a kept static.
% The three hold distinct keys: a key is only sampled when none of them has it.
next_entry(ctx(_, _, Trie, Kept, Ev, _, _, _), Key, Value) :-
    (   trie_lookup(Trie, Key, V0)
    ->  Value = V0
    ;   Key = observation(_)
    ->  get_assoc(Key, Ev, V0), Value = V0
    ;   Key = static(_)
    ->  get_assoc(Key, Kept, V0), Value = V0
    ).

% Every Key-Value at t+1 unifying with non-ground Key, in the standard order of the keys (the
% order gen_assoc/3 gave when the state at t+1 was one assoc).
next_entries(Ctx, Key, Pairs) :-
    Ctx = ctx(_, _, Trie, Kept, _, _, _, _),
    findall(Key-V, trie_gen(Trie, Key, V), Sampled),
    (   \+ Key \= observation(_)
    ->  evidence_range(Ctx, Key, Given)
    ;   Given = []
    ),
    (   \+ Key \= static(_)
    ->  findall(Key-V, ( Key = static(_), assoc_range(Key, Kept, V) ), Statics)
    ;   Statics = []
    ),
    append([Sampled, Given, Statics], All),
    msort(All, Pairs).

% The value of Head at t+1: sampled now if a clause defines it and it is not sampled yet.
next_value(Ctx, Head, Value) :-
    next_raw(Ctx, Head, V0),
    (   V0 = '$g'(_, _) -> materialized(Ctx, next(Head), V0, Value) ; Value = V0 ).

% The same, a kept gaussian as '$lz'(next(Head), M, S) (a lazy read, ddc_compile).
lazy_next_value(Ctx, Head, Value) :-
    next_raw(Ctx, Head, V0),
    (   V0 = '$g'(M, S) -> Value = '$lz'(next(Head), M, S) ; Value = V0 ).

next_raw(Ctx, Head, Value) :-
    (   ground(Head)
    ->  (   next_entry(Ctx, Head, Value0)
        ->  Value = Value0
        ;   define_one(Ctx, Head),
            next_entry(Ctx, Head, Value)
        )
    ;   define_all(Ctx, Head),
        next_entries(Ctx, Head, Pairs),
        member(Head-Value, Pairs)
    ).

% Ground Head by the first clause whose body holds; fails if none does. A failure that wrote
% nothing is remembered like define_all/2's runs.
define_one(Ctx, Head) :-
    Ctx = ctx(Model, _, _, _, _, Gen, Memo, _),
    arg(1, Gen, G0),
    \+ trie_lookup(Memo, none(Head), G0),
    (   once(Model:'$ddc_trans_goal'(Head, Dist, Ctx))
    ->  ensure_next(Ctx, Head, Dist)
    ;   arg(1, Gen, G0)
    ->  trie_update(Memo, none(Head), G0),
        fail
    ;   fail
    ).

now_value(Ctx, Head, Value) :-
    now_raw(Ctx, Head, V0),
    (   V0 = '$g'(_, _) -> materialized(Ctx, now(Head), V0, Value) ; Value = V0 ).

% The same, a kept gaussian as '$lz'(now(Head), M, S) (a lazy read, ddc_compile): as this step
% conditioned it, or its sample if it was sampled.
lazy_now_value(Ctx, Head, Value) :-
    now_raw(Ctx, Head, V0),
    (   V0 = '$g'(M0, S0)
    ->  arg(7, Ctx, Memo),
        (   trie_lookup(Memo, now(Head), E)
        ->  (   E = v(X) -> Value = X ; E = '$g'(M, S), Value = '$lz'(now(Head), M, S) )
        ;   Value = '$lz'(now(Head), M0, S0)
        )
    ;   Value = V0
    ).

now_raw(Ctx, Head, Value) :-
    arg(2, Ctx, Now),
    (   ground(Head) -> get_assoc(Head, Now, Value) ; assoc_range(Head, Now, Value) ).

%!  assoc_range(+Pattern, +Assoc, -Value) is nondet.
%   gen_assoc(Pattern, Assoc, Value) without the walk over the whole assoc: the keys that can
%   unify with Pattern lie in one range of the standard order (those of one functor, of one
%   first argument, ...), so only the subtrees that reach into it are entered. Same solutions,
%   in the same (ascending) order. A body reading attributes(A):t with A unbound walked every
%   key of the state.
assoc_range(_, t, _) :- !, fail.
assoc_range(P, t(K, V, _, L, R), Val) :-
    key_order(P, K, O),
    (   O = (<)
    ->  assoc_range(P, R, Val)
    ;   O = (>)
    ->  assoc_range(P, L, Val)
    ;   (   assoc_range(P, L, Val)
        ;   P = K, Val = V
        ;   assoc_range(P, R, Val)
        )
    ).

% key_order(+Pattern, +Key, -Order): (<) if Key comes before every key unifying with Pattern
% in the standard order, (>) if after all of them, (=) if it may be one of them (or has some
% on either side). Arguments are compared left to right until the first one that is not
% ground: the order of what follows it says nothing about the keys that unify.
key_order(P, K, O) :-
    (   var(P)
    ->  O = (=)
    ;   ground(P)
    ->  compare(O, K, P)
    ;   compound(K)
    ->  compound_name_arity(P, PN, PA),
        compound_name_arity(K, KN, KA),
        (   KA =\= PA
        ->  compare(O, KA, PA)
        ;   KN \== PN
        ->  compare(O, KN, PN)
        ;   args_order(1, PA, P, K, O)
        )
    ;   O = (<)  % P is compound: every key that is not comes before
    ).

args_order(I, N, P, K, O) :-
    (   I > N
    ->  O = (=)
    ;   arg(I, P, PI),
        arg(I, K, KI),
        key_order(PI, KI, OI),
        (   OI == (=), ground(PI)
        ->  I1 is I + 1,
            args_order(I1, N, P, K, O)
        ;   O = OI
        )
    ).

% observation(O) ~= V in a body: the evidence (or an observation a body sampled at t+1).
observation_value(Ctx, O, V) :-
    Key = observation(O),
    (   ground(O)
    ->  next_entry(Ctx, Key, V0), V = V0
    ;   arg(3, Ctx, Trie),
        (   trie_gen(Trie, Key, _)
        ->  next_entries(Ctx, Key, Pairs),
            member(Key-V, Pairs)
        ;   evidence_range(Ctx, Key, Given),
            member(Key-V, Given)
        )
    ).

% The Key-Value pairs of the evidence unifying with non-ground Key, in ascending order of the
% keys; kept for the step by Key's variant (occluders_near/2 and containers_near/2 read every
% observed position in every particle).
evidence_range(Ctx, Key, Pairs) :-
    arg(8, Ctx, Cache),
    (   trie_lookup(Cache, Key, Pairs0)
    ->  Pairs = Pairs0
    ;   arg(5, Ctx, Ev),
        findall(Key-V, assoc_range(Key, Ev, V), Pairs0),
        (   ground(Pairs0)
        ->  trie_insert(Cache, Key, Pairs0)
        ;   true
        ),
        Pairs = Pairs0
    ).

%!  holds(+Body, +Ctx) is nondet.
%   Body evaluated in the particle of Ctx. If-then-else comes before the disjunction it is
%   written with, so its condition reads random variables like any other goal.
holds(true, _) :- !.
holds((A, B), C) :- !, holds(A, C), holds(B, C).
holds((Co -> T ; E), C) :- !, ( holds(Co, C) -> holds(T, C) ; holds(E, C) ).
holds((A ; B), C) :- !, ( holds(A, C) ; holds(B, C) ).
holds((Co -> T), C) :- !, ( holds(Co, C) -> holds(T, C) ).
holds(\+ A, C) :- !, \+ holds(A, C).
holds(findall_forward(T, G, L), C) :- !, findall(T, holds(G, C), L).
holds((X:(t+1) ~= V), C) :- !, next_value(C, X, V).
holds((X:t ~= V), C) :- !, now_value(C, X, V).
holds((current(X) ~= V), C) :- !, now_value(C, X, V).
holds(X:(t+1), C) :- !, next_value(C, X, true).
holds(X:t, C) :- !, now_value(C, X, true).
holds((observation(O) ~= V), C) :- !, observation_value(C, O, V).
holds((X ~= V), C) :- !, static_value(C, X, V).
holds(G, C) :- arg(1, C, M), \+ \+ M:'$ddc_sdet'(G, _), !,
    M:'$ddc_sdet'(G, Body),
    holds(Body, C).
holds(G, C) :- arg(1, C, M), call(M:G).

% A static random variable, sampled once per particle, kept under static(X) in its state.
static_value(Ctx, X, V) :-
    Ctx = ctx(M, Now, Trie, _, _, _, _, _),
    Key = static(X),
    (   get_assoc(Key, Now, V0) -> V = V0
    ;   trie_lookup(Trie, Key, V0) -> V = V0
    ;   M:'$ddc_static_goal'(X, Dist, Ctx)
    ->  ddc_sample(Dist, V0),
        ( Dist = val(_) -> true ; drew(Ctx) ),
        put_next(Ctx, static(X), V0),
        V = V0
    ).

query_holds(current(X) ~= V, C) :- !, holds((X:t ~= V), C).
query_holds(current(G), C) :- !, holds(G:t, C).
query_holds((X ~= V), C) :- !, holds((X:t ~= V), C).
query_holds(G, C) :- arg(1, C, M), \+ \+ M:'$ddc_sdet'(G, _), !, holds(G, C).
query_holds(G, C) :- holds(G:t, C).

