% Compiles a model read by ddc_model into the clause tables the particle filter evaluates
% (README "Reasoning"): each clause body becomes a Prolog clause, once per model, instead of
% being interpreted for every particle. Compiled into anchorlab after the distributions.
:- module(ddc_compile, [ddc_ensure_tables/1, ddc_build_tables/1]).

:- use_module(library(lists)).
:- use_module(library(occurs)).
:- import(ddc_model:ddc_clause/6).

:- op(700, xfx, ~).
:- op(700, xfx, ~=).

%!  ddc_ensure_tables(+Model) is det.
%   Builds Model's tables unless they are there.
%!  ddc_build_tables(+Model) is det.
%   (Re)builds Model's tables from its ddc_clause/6 facts.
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
ddc_ensure_tables(Model) :-
    (   catch(Model:'$ddc_patterns'(_), error(existence_error(_, _), _), fail)
    ->  true
    ;   ddc_build_tables(Model)
    ).

ddc_build_tables(Model) :-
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
    mark_lazy_reads((Head, Dist, Body), Dist, Body, Marked),
    compile_body(Marked, Model, Ctx, Goal),
    compiled_head(Kind, Head, Dist, Ctx, Compiled),
    assertz(Model:(Compiled :- Goal)).

compiled_head(transition, Head, Dist, Ctx, '$ddc_trans_goal'(Head, Dist, Ctx)).
compiled_head(transition_det, Head, Dist, Ctx, '$ddc_trans_goal'(Head, Dist, Ctx)).
compiled_head(static, Head, Dist, Ctx, '$ddc_static_goal'(Head, Dist, Ctx)).
compiled_head(static_det, Head, _, Ctx, '$ddc_sdet_goal'(Head, Ctx)).

%!  compile_body(+Body, +Model, ?Ctx, -Goal) is det.
%   Goal, run in Model's module with Ctx the evaluation context, does what holds(Body, Ctx)
%   does. Case by case as in holds/2 and in its order.
compile_body(B, _, C, ddc_particle:holds(B, C)) :- runtime_shape(B), !.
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
compile_body('$lazy_next'(X, V), _, C, ddc_particle:lazy_next_value(C, X, V)) :- !.
compile_body('$lazy_now'(X, V), _, C, ddc_particle:lazy_now_value(C, X, V)) :- !.
compile_body((X:(t+1) ~= V), _, C, ddc_particle:next_value(C, X, V)) :- !.
compile_body((X:t ~= V), _, C, ddc_particle:now_value(C, X, V)) :- !.
compile_body((current(X) ~= V), _, C, ddc_particle:now_value(C, X, V)) :- !.
compile_body(X:(t+1), _, C, ddc_particle:next_value(C, X, true)) :- !.
compile_body(X:t, _, C, ddc_particle:now_value(C, X, true)) :- !.
compile_body((observation(O) ~= V), _, C, ddc_particle:observation_value(C, O, V)) :- !.
compile_body((X ~= V), _, C, ddc_particle:static_value(C, X, V)) :- !.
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

% Reads that need not sample a gaussian kept unsampled (ddc_filter's lazy gaussians), marked
% '$lazy_now'(X, V) or '$lazy_next'(X, V) for compile_body/4:
% - the read of the mean of the clause's own gaussian, gaussian(V, Cov) with V bound by this
%   read alone: the next value is the gaussian composed with it, or the observation is weighed
%   by its marginal density (ddc_filter, lazy_gaussian/5 and observation_density/5);
% - a read whose value is used nowhere else (pos(A):t ~= _, \+ x:t ~= _): it asks only
%   whether the variable has a value.
% Every other read of a kept gaussian samples it.
mark_lazy_reads(Clause, Dist, Body, Marked) :-
    (   nonvar(Dist), Dist = gaussian(Mean, _), var(Mean),
        occurrences_of_var(Mean, Clause, 2)
    ->  MeanVar = Mean
    ;   MeanVar = none
    ),
    mark_reads(Body, Clause, MeanVar, Marked).

mark_reads(B, _, _, B) :- var(B), !.
mark_reads((A, B), Cl, M, (MA, MB)) :- !, mark_reads(A, Cl, M, MA), mark_reads(B, Cl, M, MB).
mark_reads((A ; B), Cl, M, (MA ; MB)) :- !, mark_reads(A, Cl, M, MA), mark_reads(B, Cl, M, MB).
mark_reads((A -> B), Cl, M, (MA -> MB)) :- !, mark_reads(A, Cl, M, MA), mark_reads(B, Cl, M, MB).
mark_reads(\+ A, Cl, M, \+ MA) :- !, mark_reads(A, Cl, M, MA).
mark_reads((X:T ~= V), Cl, M, Marked) :-
    nonvar(X), nonvar(T), var(V),
    (   V == M
    ->  true
    ;   occurrences_of_var(V, Cl, 1)
    ),
    !,
    (   T == t -> Marked = '$lazy_now'(X, V)
    ;   T == (t+1) -> Marked = '$lazy_next'(X, V)
    ;   Marked = (X:T ~= V)
    ).
mark_reads(G, _, _, G).
