% The DDC particle filter over a model read by ddc_model (README "Reasoning"). Each particle
% is a weight and a state: an assoc from ground random-variable terms to values (true for the
% facts of deterministic clauses). A step samples every variable at t+1 that a transition clause
% defines, weighs each particle by the densities of the evidence, normalises, and resamples
% systematically when the effective sample size falls under a threshold.
:- module(ddc_filter, [ddc_init/3, ddc_step/3, ddc_query/3, ddc_ess/2,
                       ddc_particle_numbers/4, ddc_relations/3, ddc_free/1]).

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
    build_tables(Model),
    empty_assoc(Empty),
    W is 1 / N,
    length(Ps, N),
    maplist(=(W-Empty), Ps),
    nb_setval(Model, filter(Ps, 0)).

%!  ddc_free(+Model) is det.
%   Frees Model's particles (kept by this thread) and its clauses: a filter no one uses must not
%   keep its particles alive for every later garbage collection to scan.
ddc_free(Model) :-
    ignore(nb_delete(Model)),
    ddc_model:ddc_unload_model(Model).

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
    ensure_tables(Model),
    Model:'$ddc_patterns'(Patterns),
    Model:'$ddc_keeps_statics'(Keeps),
    % The evidence is the same for every particle: one assoc for all of them.
    empty_assoc(Empty),
    give_evidence(Evidence, Empty, Ev),
    % Reads of the evidence with unbound arguments give the same answers in every particle:
    % found once a step (evidence_range/3).
    trie_new(EvCache),
    step_particles(Ps, step(Model, Patterns, Evidence, Ev, Keeps, EvCache), Weighted),
    trie_destroy(EvCache),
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

% Per-model clause tables, asserted into the model's own module so that SWI-Prolog indexes
% them on the head (the per-particle path used to scan every ddc_clause/6 of the model for each
% lookup). ddc_load_model/3 abolishes the model module's predicates, so a reloaded model gets
% new tables at its next init or step.
%   '$ddc_trans'(Head, Dist, Body)   transition and transition_det clauses, in file order
%   '$ddc_static'(Head, Dist, Body)  static clauses
%   '$ddc_sdet'(Head, Body)          static_det clauses
%   '$ddc_patterns'(Patterns)        one most general head per functor a transition clause
%                                    defines (observations excepted), in order of first clause
%   '$ddc_keeps_statics'(Bool)       whether a state can hold static(_) keys
ensure_tables(Model) :-
    (   catch(Model:'$ddc_patterns'(_), error(existence_error(_, _), _), fail)
    ->  true
    ;   build_tables(Model)
    ).

build_tables(Model) :-
    Tables = ['$ddc_trans'/3, '$ddc_static'/3, '$ddc_sdet'/2, '$ddc_patterns'/1,
              '$ddc_keeps_statics'/1, '$ddc_trans_goal'/3, '$ddc_static_goal'/3,
              '$ddc_sdet_goal'/2],
    forall(member(Name/Arity, Tables),
           ( functor(H, Name, Arity), dynamic(Model:Name/Arity), retractall(Model:H) )),
    forall(ddc_clause(Model, Kind, Head, Dist, Body, _),
           table_clause(Kind, Model, Head, Dist, Body)),
    % The compiled bodies need every static_det head: a goal is a helper call or plain Prolog
    % by whether a static_det head unifies with it (holds/2).
    forall(ddc_clause(Model, Kind, Head, Dist, Body, _),
           compile_clause(Kind, Model, Head, Dist, Body)),
    findall(P, ( ddc_clause(Model, Kind, Head, _, _, _), memberchk(Kind, [transition, transition_det]),
                 Head \= observation(_),
                 functor(Head, Name, Arity), functor(P, Name, Arity) ),
            Ps0),
    unique_variants(Ps0, [], Patterns),
    assertz(Model:'$ddc_patterns'(Patterns)),
    % A state holds static(_) keys only from a static clause (or a transition clause whose head
    % unifies with static(_)).
    (   (   ddc_clause(Model, static, _, _, _, _)
        ;   ddc_clause(Model, Kind, static(_), _, _, _), memberchk(Kind, [transition, transition_det])
        )
    ->  Keeps = true
    ;   Keeps = false
    ),
    assertz(Model:'$ddc_keeps_statics'(Keeps)).

table_clause(transition, Model, Head, Dist, Body) :- assertz(Model:'$ddc_trans'(Head, Dist, Body)).
table_clause(transition_det, Model, Head, Dist, Body) :- assertz(Model:'$ddc_trans'(Head, Dist, Body)).
table_clause(static, Model, Head, Dist, Body) :- assertz(Model:'$ddc_static'(Head, Dist, Body)).
table_clause(static_det, Model, Head, _, Body) :- assertz(Model:'$ddc_sdet'(Head, Body)).

% Each body also as a Prolog clause, compiled once per model: holds/2's dispatch on the body's
% shape ran for every goal of every body of every particle, and was most of a step. The clause
% '$ddc_trans_goal'(Head, Dist, Ctx) :- Goal holds exactly when holds(Body, Ctx) does, with the
% same solutions in the same order (compile_body/4). holds/2 stays for queries.
compile_clause(Kind, Model, Head, Dist, Body) :-
    compile_body(Body, Model, Ctx, Goal),
    compiled_head(Kind, Head, Dist, Ctx, Compiled),
    assertz(Model:(Compiled :- Goal)).

compiled_head(transition, Head, Dist, Ctx, '$ddc_trans_goal'(Head, Dist, Ctx)).
compiled_head(transition_det, Head, Dist, Ctx, '$ddc_trans_goal'(Head, Dist, Ctx)).
compiled_head(static, Head, Dist, Ctx, '$ddc_static_goal'(Head, Dist, Ctx)).
compiled_head(static_det, Head, _, Ctx, '$ddc_sdet_goal'(Head, Ctx)).

%!  compile_body(+Body, +Model, ?Ctx, -Goal) is det.
%   Goal, run in Model's module with Ctx the evaluation context, does what holds(Body, Ctx)
%   does. Case by case as in holds/2 and in its order.
compile_body(B, _, C, ddc_filter:holds(B, C)) :- runtime_shape(B), !.
compile_body(true, _, _, true) :- !.
compile_body((A, B), M, C, (GA, GB)) :- !,
    compile_body(A, M, C, GA), compile_body(B, M, C, GB).
compile_body((Co -> T ; E), M, C, (GCo -> GT ; GE)) :- !,
    compile_body(Co, M, C, GCo), compile_body(T, M, C, GT), compile_body(E, M, C, GE).
compile_body((A ; B), M, C, (GA ; GB)) :- !,
    compile_body(A, M, C, GA), compile_body(B, M, C, GB).
compile_body((Co -> T), M, C, (GCo -> GT)) :- !,
    compile_body(Co, M, C, GCo), compile_body(T, M, C, GT).
compile_body(\+ A, M, C, \+ GA) :- !,
    compile_body(A, M, C, GA).
compile_body(findall_forward(T, G, L), M, C, findall(T, GG, L)) :- !,
    compile_body(G, M, C, GG).
compile_body((X:(t+1) ~= V), _, C, ddc_filter:next_value(C, X, V)) :- !.
compile_body((X:t ~= V), _, C, ddc_filter:now_value(C, X, V)) :- !.
compile_body((current(X) ~= V), _, C, ddc_filter:now_value(C, X, V)) :- !.
compile_body(X:(t+1), _, C, ddc_filter:next_value(C, X, true)) :- !.
compile_body(X:t, _, C, ddc_filter:now_value(C, X, true)) :- !.
compile_body((observation(O) ~= V), _, C, ddc_filter:observation_value(C, O, V)) :- !.
compile_body((X ~= V), _, C, ddc_filter:static_value(C, X, V)) :- !.
compile_body(G, M, C, Goal) :-
    callable(G),
    findall(H, ddc_clause(M, static_det, H, _, _, _), Heads),
    Heads \== [],
    \+ \+ memberchk(G, Heads),
    !,
    % holds/2 calls a static_det helper only if one of its heads unifies with the goal as it is
    % when called; a head more general than the goal as written always does.
    (   member(H, Heads), subsumes_term(H, G)
    ->  Goal = '$ddc_sdet_goal'(G, C)
    ;   Goal = ( \+ \+ '$ddc_sdet'(G, _) -> '$ddc_sdet_goal'(G, C) ; G )
    ).
compile_body(G, _, _, Goal) :-
    % Plain Prolog, as call(M:G): a cut in it is local to it.
    (   plain_inline(G) -> Goal = G ; Goal = call(G) ).

% A goal whose case in holds/2 depends on what its variables are bound to when it runs (the
% case's head would bind them): left to holds/2 then.
runtime_shape(B) :- var(B), !.
runtime_shape((A ; _)) :- var(A), !.
runtime_shape((X ~= _)) :- var(X), !.
runtime_shape((X:T ~= _)) :- ( var(X) ; var(T) ), !.
runtime_shape(_:T) :- var(T), !.

% A plain goal that can stand in the compiled clause as it is: no cut to escape it, no control
% construct whose meaning the clause would change.
plain_inline(G) :-
    callable(G),
    \+ G = !,
    \+ G = (_ *-> _),
    \+ G = (_ , _), \+ G = (_ ; _), \+ G = (_ -> _), \+ G = (\+ _),
    \+ G = _:_.

unique_variants([], Acc, Out) :- reverse(Acc, Out).
unique_variants([P|Ps], Acc, Out) :-
    (   member(Q, Acc), Q =@= P -> Acc1 = Acc ; Acc1 = [P|Acc] ),
    unique_variants(Ps, Acc1, Out).

step_particles([], _, []).
step_particles([P|Ps], Step, [Q|Qs]) :-
    step_particle(Step, P, Q),
    step_particles(Ps, Step, Qs).

% One particle: the next state, and its weight times the likelihood of the evidence.
% The evaluation context ctx(Model, Now, Next, Kept, Evidence, Gen, Memo, EvCache) is passed
% down, not a
% global: Now is the particle's state at t; Next a trie of what is sampled at t+1
% (non-backtrackable like the nb_setval it replaces, but each write copies only the new entry);
% Kept the assoc whose static(_) entries the state keeps (Now), Evidence the step's
% observations. The state at t+1 is Kept's statics, the evidence and the trie, without the
% observations. Gen = gen(N) counts the writes to Next; Memo (a trie) remembers evaluations
% that wrote nothing (see define_all/2); EvCache (a trie, one a step) the evidence's answers
% to partly bound reads (evidence_range/3).
step_particle(step(Model, Patterns, Evidence, Ev, Keeps, EvCache), W-Now, W1-Next) :-
    trie_new(Trie),
    trie_new(Memo),
    Ctx = ctx(Model, Now, Trie, Now, Ev, gen(0), Memo, EvCache),
    define_patterns(Patterns, Ctx),
    % What the likelihoods' bodies sample is not part of the state (as before).
    findall(K-V, trie_gen(Trie, K, V), Defined0),
    (   trie_gen(Trie, observation(_), _)
    ->  without_observations(Defined0, Defined)
    ;   Defined = Defined0
    ),
    likelihoods(Evidence, Ctx, W, W1),
    trie_destroy(Memo),
    trie_destroy(Trie),
    next_state(Keeps, Now, Defined, Next).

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

likelihoods([], _, W, W).
likelihoods([E|Es], Ctx, W0, W) :-
    likelihood(E, Ctx, W0, W1),
    likelihoods(Es, Ctx, W1, W).

likelihood((observation(O) ~= V), Ctx, W0, W) :-
    arg(1, Ctx, Model),
    (   Model:'$ddc_trans_goal'(observation(O), Dist, Ctx)
    ->  ddc_density(Dist, V, P),
        W is W0 * P
    ;   W = W0  % no clause defines this observation here: it says nothing of the particle
    ).

% Every ground instance of Head whose clause body holds gets its value at t+1.
define_next(Ctx, Head) :-
    arg(1, Ctx, Model),
    Model:'$ddc_trans_goal'(Head, Dist, Ctx),
    ground(Head),
    ensure_next(Ctx, Head, Dist).

ensure_next(Ctx, Head, Dist) :-
    (   next_entry(Ctx, Head, _)
    ->  true
    ;   ( Dist == none -> Value = true ; ddc_sample(Dist, Value) ),
        put_next(Ctx, Head, Value)
    ).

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
        put_next(Ctx, static(X), V0),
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
    ensure_tables(Model),
    empty_assoc(Empty),
    findall(Goal-W,
            ( member(W-S, Ps),
              query_particle(Model, S, Empty, Goal) ),
            Pairs),
    msort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Grouped),
    maplist([G-Ws, G-P]>>sum_list(Ws, P), Grouped, Answers).

% A query sees the particle's state at t and an empty t+1 (nothing kept, no evidence).
query_particle(Model, S, Empty, Goal) :-
    trie_new(Trie),
    trie_new(Memo),
    trie_new(EvCache),
    query_holds(Goal, ctx(Model, S, Trie, Empty, Empty, gen(0), Memo, EvCache)).

query_holds(current(X) ~= V, C) :- !, holds((X:t ~= V), C).
query_holds(current(G), C) :- !, holds(G:t, C).
query_holds((X ~= V), C) :- !, holds((X:t ~= V), C).
query_holds(G, C) :- arg(1, C, M), \+ \+ M:'$ddc_sdet'(G, _), !, holds(G, C).
query_holds(G, C) :- holds(G:t, C).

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
