% The DDC particle filter over a model read by ddc_model (README "Reasoning"). A step gives every
% particle the variables at t+1 that the transition clauses define (ddc_particle), weighs it by
% the densities of the evidence, normalises, and resamples systematically when the effective
% sample size falls under a threshold.
%
% Equal particles are kept once, as a group g(Weight, Count, State): Weight the sum of its
% Count particles' weights. A group whose step draws no random number (lazy gaussians,
% ddc_particle) has one successor for all its particles; otherwise each particle is stepped on
% its own, and successors that are equal are joined again. Each group's draws come from a
% stream of its own, named by (seed, step, group, copy): the result does not depend on the
% order the groups are stepped in, so blocks of groups can be stepped on several threads.
:- module(ddc_filter, [ddc_init/3, ddc_step/3, ddc_query/3, ddc_ess/2, ddc_groups/2,
                       ddc_particle_numbers/4, ddc_relations/3, ddc_free/1]).

:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
% Loaded from text after these, so they are imported by name, not by file.
:- import(ddc_distributions:ddc_stream/1).
:- import(ddc_distributions:ddc_random_float/1).
:- import(ddc_compile:ddc_build_tables/1).
:- import(ddc_compile:ddc_ensure_tables/1).
:- import(ddc_particle:ddc_step_state/6).
:- import(ddc_particle:ddc_query_state/4).
:- import(ddc_particle:ddc_state_value/3).

:- op(700, xfx, ~).
:- op(700, xfx, ~=).

%!  ddc_init(+Model, +Particles, +Seed) is det.
%   Particles empty particles of equal weight (one group); their draws seeded by Seed.
ddc_init(Model, N, Seed) :-
    ddc_build_tables(Model),
    empty_assoc(Empty),
    nb_setval(Model, filter([g(1.0, N, Empty)], 0, Seed, N)).

%!  ddc_free(+Model) is det.
%   Frees Model's particles (kept by this thread) and its clauses: a filter no one uses must not
%   keep its particles alive for every later garbage collection to scan.
ddc_free(Model) :-
    ignore(nb_delete(Model)),
    ddc_model:ddc_unload_model(Model).

%!  ddc_ess(+Model, -ESS) is det.
%   1 / Σ w² over the particles.
ddc_ess(Model, ESS) :-
    nb_getval(Model, filter(Gs, _, _, _)),
    ess(Gs, ESS).

%!  ddc_groups(+Model, -Groups) is det.
%   How many distinct particles (groups of equal ones) the filter holds.
ddc_groups(Model, Groups) :-
    nb_getval(Model, filter(Gs, _, _, _)),
    length(Gs, Groups).

%!  ddc_step(+Model, +Evidence, +Options) is det.
%   Evidence: a list of observation(Term) ~= Value. Options: resample_below(F) (fraction of the
%   particle count, default 0.5), threads(K) (Prolog threads to step the groups on, default 1;
%   the result is the same for every K), max_groups(M) (distinct particles kept after the
%   step, and about M copies stepped of the particles whose step draws; 0 for no bound, the
%   default).
ddc_step(Model, Evidence, Options) :-
    option_value(Options, resample_below(Fraction), 0.5),
    option_value(Options, threads(Threads), 1),
    option_value(Options, max_groups(MaxGroups), 0),
    nb_getval(Model, filter(Gs, T, Seed, N)),
    ddc_ensure_tables(Model),
    Model:'$ddc_patterns'(Patterns),
    Model:'$ddc_keeps_statics'(Keeps),
    % The evidence is the same for every particle: one assoc for all of them.
    empty_assoc(Empty),
    give_evidence(Evidence, Empty, Ev),
    numbered(Gs, 0, Numbered),
    Step = step(Model, Patterns, Evidence, Ev, Keeps),
    step_blocks(Numbered, plan(Step, MaxGroups, N), Seed, T, Threads, Stepped),
    join_equal(Stepped, Joined),
    normalise(Joined, N, Normal),
    ess(Normal, ESS),
    (   ESS < Fraction * N
    ->  ddc_stream([Seed, T, -1]),
        systematic_resample(Normal, N, N, Resampled)
    ;   Resampled = Normal
    ),
    bound_groups(Resampled, N, MaxGroups, Seed, T, Next),
    T1 is T + 1,
    nb_setval(Model, filter(Next, T1, Seed, N)).

option_value(Options, Option, Default) :-
    (   memberchk(Option, Options) -> true ; arg(1, Option, Default) ).

numbered([], _, []).
numbered([G|Gs], I, [I-G|Out]) :- I1 is I + 1, numbered(Gs, I1, Out).

give_evidence([], A, A).
give_evidence([(observation(O) ~= V)|Rest], A0, A) :-
    put_assoc(observation(O), A0, V, A1),
    give_evidence(Rest, A1, A).

% The groups cut into Threads blocks of consecutive groups, all but the first stepped by worker
% threads; the successors in the order of the groups. One thread when there are few groups:
% handing groups to a worker and their successors back costs more than stepping them.
step_blocks(Numbered, Step, Seed, T, Threads, Stepped) :-
    length(Numbered, G),
    (   Threads > 1, G >= 2 * Threads
    ->  Size is (G + Threads - 1) // Threads,
        blocks(Numbered, Size, [First|Others]),
        length(Others, K),
        workers(K, Workers),
        message_queue_create(Replies),
        call_cleanup(( numlist(1, K, Ids),
                       maplist(send_block(Step, Seed, T, Replies), Workers, Ids, Others),
                       step_block(First, Step, Seed, T, FirstOut),
                       maplist(block_reply(Replies), Ids, OtherOuts) ),
                     message_queue_destroy(Replies)),
        append([FirstOut|OtherOuts], Stepped)
    ;   step_block(Numbered, Step, Seed, T, Stepped)
    ).

blocks([], _, []) :- !.
blocks(List, Size, [Block|Blocks]) :-
    length(List, Len),
    Take is min(Size, Len),
    length(Block, Take),
    append(Block, Rest, List),
    blocks(Rest, Size, Blocks).

% Worker threads are made once and kept: a new thread would grow its stacks again every step,
% which cost more than the step.
:- dynamic ddc_worker/1.
workers(K, Workers) :-
    findall(W, ddc_worker(W), Known),
    length(Known, Have),
    (   Have >= K
    ->  true
    ;   Missing is K - Have,
        forall(between(1, Missing, _),
               ( thread_create(worker_loop, Id, [detached(true)]), assertz(ddc_worker(Id)) ))
    ),
    findall(W, ddc_worker(W), All),
    length(Workers, K),
    append(Workers, _, All).

worker_loop :-
    thread_get_message(block(Replies, Id, Goal, Result)),
    (   catch(Goal, E, true)
    ->  ( var(E) -> Reply = done(Result) ; Reply = raised(E) )
    ;   Reply = failed
    ),
    thread_send_message(Replies, reply(Id, Reply)),
    worker_loop.

send_block(Step, Seed, T, Replies, Worker, Id, Block) :-
    thread_send_message(Worker,
                        block(Replies, Id, step_block(Block, Step, Seed, T, Out), Out)).

% A block's successors; a model error raised on the worker is raised again here.
% (Replies come in any order: thread_get_message/2 waits for the one that unifies.)
block_reply(Replies, Id, Out) :-
    thread_get_message(Replies, reply(Id, Reply)),
    (   Reply = done(Out0) -> Out = Out0
    ;   Reply = raised(E) -> throw(E)
    ;   throw(error(ddc_worker_failed(Id), _))
    ).

step_block(Numbered, Step, Seed, T, Stepped) :-
    % Reads of the evidence with unbound arguments give the same answers in every particle:
    % found once a step and thread (ddc_particle's evidence_range/3).
    trie_new(EvCache),
    foldl(step_group(Step, EvCache, Seed, T), Numbered, Stepped0, []),
    trie_destroy(EvCache),
    % Hashed here, on the block's thread, for join_equal/2.
    maplist(hashed, Stepped0, Stepped).

hashed(g(W, N, S), H-g(W, N, S)) :- term_hash(S, H).

% The successors of group I, prepended to the difference list. A group whose step draws is
% stepped once per copy: one for each of its particles, or, under max_groups(MaxGroups), about
% MaxGroups * N / Total copies (at least one), the N particles dealt among them in turn. Without
% that a step that draws costs a call of the model for every particle, however few the groups.
step_group(plan(Step, MaxGroups, Total), EvCache, Seed, T, I-g(W, N, S), Out, Tail) :-
    ddc_stream([Seed, T, I, 0]),
    ddc_step_state(Step, EvCache, S, S1, L, Draws),
    (   Draws =:= 0
    ->  W1 is W * L,
        Out = [g(W1, N, S1)|Tail]
    ;   copies(MaxGroups, Total, N, Copies),
        Wp is W / N,
        share(0, Copies, N, N0),
        W1 is Wp * N0 * L,
        Out = [g(W1, N0, S1)|More],
        step_copies(1, Copies, N, Step, EvCache, Seed, T, I, Wp, S, More, Tail)
    ).

copies(0, _, N, N) :- !.
copies(MaxGroups, Total, N, Copies) :-
    Copies is min(N, max(1, ceiling(MaxGroups * N / Total))).

% Particles of copy C among Copies copies sharing N particles.
share(C, Copies, N, Count) :-
    Count is ((C + 1) * N) // Copies - (C * N) // Copies.

step_copies(C, Copies, _, _, _, _, _, _, _, _, Tail, Tail) :- C >= Copies, !.
step_copies(C, Copies, N, Step, EvCache, Seed, T, I, Wp, S, [g(W1, K, S1)|More], Tail) :-
    ddc_stream([Seed, T, I, C]),
    ddc_step_state(Step, EvCache, S, S1, L, _),
    share(C, Copies, N, K),
    W1 is Wp * K * L,
    C1 is C + 1,
    step_copies(C1, Copies, N, Step, EvCache, Seed, T, I, Wp, S, More, Tail).

% Groups (Hash-Group) with equal states joined, in the order of their first one: equal states
% are found by their hash, then compared.
join_equal([_-G], [G]) :- !.
join_equal(Hashed, Joined) :-
    numbered_keyed(Hashed, 0, Keyed),
    keysort(Keyed, ByHash),
    group_pairs_by_key(ByHash, Buckets),
    foldl(join_bucket, Buckets, Merged, []),
    keysort(Merged, InOrder),
    pairs_values(InOrder, Joined).

numbered_keyed([], _, []).
numbered_keyed([H-G|Rest], I, [H-(I-G)|Out]) :- I1 is I + 1, numbered_keyed(Rest, I1, Out).

join_bucket(_-Members, Out, Tail) :- join_members(Members, Out, Tail).

join_members([], Tail, Tail).
join_members([I-g(W, N, S)|Rest], [I-g(W1, N1, S)|Out], Tail) :-
    same_state(Rest, S, W, N, W1, N1, Others),
    join_members(Others, Out, Tail).

same_state([], _, W, N, W, N, []).
same_state([J-g(Wj, Nj, Sj)|Rest], S, W0, N0, W, N, Others) :-
    (   Sj == S
    ->  W1 is W0 + Wj, N1 is N0 + Nj, Others = Others1
    ;   W1 = W0, N1 = N0, Others = [J-g(Wj, Nj, Sj)|Others1]
    ),
    same_state(Rest, S, W1, N1, W, N, Others1).

sum_weights([], S, S).
sum_weights([g(W, _, _)|Rest], S0, S) :- S1 is S0 + W, sum_weights(Rest, S1, S).

% Σ over the particles of w², a group of N holding N particles of weight W / N each.
ess(Gs, ESS) :-
    foldl([g(W, N, _), S0, S]>>(S is S0 + W * W / N), Gs, 0.0, Sq),
    ESS is 1 / Sq.

normalise(Gs, Total0, Normal) :-
    sum_weights(Gs, 0.0, Total),
    (   Total > 0
    ->  maplist([g(W, N, S), g(W1, N, S)]>>(W1 is W / Total), Gs, Normal)
    ;   % every particle impossible: start again from the prior
        maplist([g(_, N, S), g(W1, N, S)]>>(W1 is N / Total0), Gs, Normal)
    ).

% More than MaxGroups distinct particles: resampled to MaxGroups draws. A step costs a call of
% the model per distinct particle, and hidden anchors with several explanations each, or with
% sampled positions, multiply them up to every particle: in the soak's hour of games the step
% went from 10 ms at one group to 300 ms and more at 300. MaxGroups systematic draws keep every
% hypothesis of weight 1 / MaxGroups or more, and the others in proportion to their weight.
bound_groups(Gs, N, MaxGroups, Seed, T, Out) :-
    (   MaxGroups > 0, length(Gs, G), G > MaxGroups
    ->  ddc_stream([Seed, T, -4]),
        systematic_resample(Gs, MaxGroups, N, Out)
    ;   Out = Gs
    ).

% K systematic draws over the cumulative weights, one uniform offset and K equally spaced
% pointers, for N particles: the pointers are dealt the N particles in turn (pointer k the
% particles from floor(k N / K) up), and each group keeps those of the pointers that fall in its
% weight, each particle of weight 1 / N. K = N is the usual resampling; K < N, at most K
% distinct particles. Needs K =< N.
systematic_resample(Gs, K, N, Out) :-
    ddc_random_float(R),
    U0 is R / K,
    resample(Gs, 0.0, 0, K, N, U0, Out).

resample([], _, _, _, _, _, []).
resample([g(W, _, S)|Rest], Cum, P, K, N, U0, Out) :-
    Cum1 is Cum + W,
    (   Rest == []
    ->  P1 = K
    ;   % the first pointer U0 + k / K at or past Cum1
        P1 is max(P, min(K, ceiling((Cum1 - U0) * K)))
    ),
    Count is (P1 * N) // K - (P * N) // K,
    (   Count > 0
    ->  W1 is Count / N,
        Out = [g(W1, Count, S)|Out1]
    ;   Out = Out1
    ),
    resample(Rest, Cum1, P1, K, N, U0, Out1).

%!  ddc_query(+Model, +Goal, -Answers) is det.
%   Answers: Instance-Probability for each distinct instance of Goal true in the current
%   particles, its probability the weight of the particles where it holds. A query that reads
%   a kept gaussian samples it, for each particle of the group on its own.
ddc_query(Model, Goal, Answers) :-
    nb_getval(Model, filter(Gs, T, Seed, _)),
    ddc_ensure_tables(Model),
    numbered(Gs, 0, Numbered),
    foldl(query_group(Model, Goal, Seed, T), Numbered, Pairs, []),
    msort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Grouped),
    maplist([G-Ws, G-P]>>sum_list(Ws, P), Grouped, Answers).

query_group(Model, Goal, Seed, T, I-g(W, N, S), Out, Tail) :-
    ddc_stream([Seed, T, -2, I, 0]),
    Gen = gen(0, 0),
    findall(Goal-W, ddc_query_state(Model, S, Goal, Gen), First),
    (   arg(2, Gen, 0)
    ->  append(First, Tail, Out)
    ;   Wp is W / N,
        numlist(0, N, Cs0), once(append(Cs, [_], Cs0)),
        findall(Goal-Wp,
                ( member(C, Cs), ddc_stream([Seed, T, -2, I, C]),
                  ddc_query_state(Model, S, Goal, gen(0, 0)) ),
                Each),
        append(Each, Tail, Out)
    ).

%!  ddc_relations(+Model, +Subject, -Answers) is det.
%   Answers: Fact-Probability for every binary fact Name(Subject, Other) true in the current
%   particles (under('block-3', 'cup-2'), occluded_by(...), any relation a model defines), most
%   probable first.
ddc_relations(Model, Subject, Answers) :-
    nb_getval(Model, filter(Gs, _, _, _)),
    findall(Fact-W,
            ( member(g(W, _, S), Gs),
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
%   the particle does not define or holds no such value for. A group of equal particles gives
%   a row for each of its particles; a kept gaussian a sample in each row (from a stream of the
%   step and group, apart from the filter's). The coupling reads positions of tracked anchors
%   this way, one call per frame.
ddc_particle_numbers(Model, Variables, Arity, Flat) :-
    nb_getval(Model, filter(Gs, T, Seed, _)),
    numbered(Gs, 0, Numbered),
    foldl(group_numbers(Variables, Arity, Seed, T), Numbered, Flat, []).

group_numbers(Variables, Arity, Seed, T, I-g(W, N, S), Out, Tail) :-
    Wp is W / N,
    (   member(X, Variables), get_assoc(X, S, '$g'(_, _))
    ->  ddc_stream([Seed, T, -3, I]),
        copies_numbers(N, Wp, Variables, S, Arity, Out, Tail)
    ;   variable_numbers(Variables, S, Arity, Row, []),
        copies_row(N, [Wp|Row], Out, Tail)
    ).

% The one row of a group without kept gaussians, N times.
copies_row(N, Row, Out, Tail) :-
    (   N =:= 0
    ->  Out = Tail
    ;   append(Row, Mid, Out),
        N1 is N - 1,
        copies_row(N1, Row, Mid, Tail)
    ).

copies_numbers(0, _, _, _, _, Tail, Tail) :- !.
copies_numbers(N, W, Variables, S, Arity, [W|Row], Tail) :-
    variable_numbers(Variables, S, Arity, Row, Mid),
    N1 is N - 1,
    copies_numbers(N1, W, Variables, S, Arity, Mid, Tail).

variable_numbers([], _, _, Tail, Tail).
variable_numbers([X|Xs], S, Arity, Out, Tail) :-
    (   ddc_state_value(S, X, V), value_numbers(V, Arity, Ns)
    ->  true
    ;   Nan is nan, length(Ns, Arity), maplist(=(Nan), Ns)
    ),
    append(Ns, Mid, Out),
    variable_numbers(Xs, S, Arity, Mid, Tail).

value_numbers(V, 1, [V]) :- number(V), !.
value_numbers(V, Arity, V) :- is_list(V), length(V, Arity), maplist(number, V).
