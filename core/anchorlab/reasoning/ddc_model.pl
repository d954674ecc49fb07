% The model language of anchorlab's DDC reasoner: Dynamic Distributional Clauses as the DC
% particle filter family writes them (README "Reasoning"). ddc_load_model/3 reads a model file
% into clauses the particle filter evaluates; plain Prolog in the file goes into the model's own
% module. Compiled into anchorlab (reasoning/prolog_engine.cpp loads it after the bootstrap).
:- module(ddc_model, [ddc_load_model/3, ddc_clause/6, ddc_builtin/2, ddc_distribution/1,
                      ddc_builtin_model/2, ddc_unload_model/1,
                      op(700, xfx, ~), op(700, xfx, ~=), op(1100, xfx, <-)]).

% H:t+1 ~ D <- Body  (also written := in older dcpf models), H ~ D := Body, H := Body.
% ':' binds tighter than '~' and '~=' (SWI-Prolog has ':' at 600), which bind tighter than
% '\+' (900) and ',' (1000); both clause arrows bind looser than ','.
:- op(700, xfx, ~).
:- op(700, xfx, ~=).
:- op(1100, xfx, <-).
:- op(1100, xfx, :=).

:- dynamic ddc_clause/6, ddc_builtin/2, ddc_builtin_model/2.

%!  ddc_builtin_model(?Name, ?Text)
%   The model files compiled into anchorlab (models/reasoning/), by their name
%   "builtin:models/reasoning/File.pl"; asserted by reasoning/prolog_engine.cpp at start.

%!  ddc_clause(?Model, ?Kind, ?Head, ?Distribution, ?Body, ?Where)
%   Kind: transition (H:t+1 ~ D), transition_det (H:t+1 <- B), static (H ~ D), static_det
%   (H := B). Distribution is none for the deterministic kinds. Where is File:Line.

%!  ddc_distribution(?Spec) is nondet.
%   The distributions a model may use, as Name/Arity.
ddc_distribution(val/1).
ddc_distribution(finite/1).
ddc_distribution(uniform/1).
ddc_distribution(gaussian/2).
ddc_distribution(indepGaussians/1).
ddc_distribution(beta/2).

%!  ddc_load_model(+File, +Model, -Problems) is det.
%   Reads File into Model (an atom naming the model; an earlier load of Model is replaced).
%   Problems: one string per error, "File:Line:Col: message", empty when the model is sound.
ddc_load_model(File, Model, Problems) :-
    retractall(ddc_clause(Model, _, _, _, _, _)),
    retractall(ddc_builtin(Model, _)),
    forget_module(Model),
    load_file(File, Model, Problems).

% Reads File's clauses into Model; a builtin: name reads the text compiled into anchorlab.
load_file(File, Model, Problems) :-
    catch(setup_call_cleanup(open_model(File, Stream),
                             read_clauses(Stream, File, Model, Problems),
                             close(Stream)),
          E,
          ( exception_line(File, E, Line), Problems = [Line] )).

open_model(File, Stream) :-
    (   ddc_builtin_model(File, Text)
    ->  open_string(Text, Stream)
    ;   sub_atom(File, 0, _, _, 'builtin:')
    ->  throw(error(existence_error(source_sink, File), _))
    ;   open(File, read, Stream)
    ).

% An included file is named relative to the including one (builtin: names too).
included_path(From, Name, Path) :-
    (   is_absolute_file_name(Name)
    ->  Path = Name
    ;   file_directory_name(From, Dir),
        atomic_list_concat([Dir, '/', Name], Path)
    ).

%!  ddc_unload_model(+Model) is det.
%   Forgets Model's clauses and the predicates of its module.
ddc_unload_model(Model) :-
    retractall(ddc_clause(Model, _, _, _, _, _)),
    retractall(ddc_builtin(Model, _)),
    forget_module(Model).

forget_module(Model) :-
    (   current_module(Model)
    ->  forall(( current_predicate(Model:Name/Arity), functor(Head, Name, Arity),
                 \+ predicate_property(Model:Head, imported_from(_)) ),
               abolish(Model:Name/Arity))
    ;   true
    ).

read_clauses(Stream, File, Model, Problems) :-
    catch(read_term(Stream, Term, [module(ddc_model), term_position(Pos)]), E, true),
    (   nonvar(E)
    ->  exception_line(File, E, Problem),
        read_clauses(Stream, File, Model, Rest),
        Problems = [Problem|Rest]
    ;   Term == end_of_file
    ->  Problems = []
    ;   stream_position_data(line_count, Pos, Line),
        catch(( add_clause(Term, Model, File:Line), Mine = [] ),
              model_error(Message),
              ( format(string(Problem), "~w:~w: ~w", [File, Line, Message]),
                Mine = [Problem] )),
        read_clauses(Stream, File, Model, Rest),
        append(Mine, Rest, Problems)
    ).

exception_line(File, error(syntax_error(What), Context), Line) :- !,
    (   ( Context = stream(_, Row, Col, _) ; Context = file(_, Row, Col, _) )
    ->  format(string(Line), "~w:~w:~w: Syntax error: ~w", [File, Row, Col, What])
    ;   format(string(Line), "~w: Syntax error: ~w", [File, What])
    ).
exception_line(File, error(existence_error(source_sink, _), _), Line) :- !,
    format(string(Line), "~w: no such model file", [File]).
exception_line(File, E, Line) :-
    format(string(Line), "~w: ~q", [File, E]).

% The header of a program written for dcpf (Nitti's DC), e.g.
%   :- use_module('../dcpf.pl'). :- set_options(default), set_query_propagation(true).
%   :- set_inference(backward(lazy)). :- initialization(init).
% It loads dcpf's libraries and sets dcpf's options: this reader has the language built in and
% no such options, so the header is read and skipped, alone or as a conjunction.
header_directive((A, B)) :- !, header_directive(A), header_directive(B).
header_directive(Goal) :-
    callable(Goal),
    functor(Goal, Name, Arity),
    memberchk(Name/Arity, [use_module/1, use_module/2, ensure_loaded/1, (initialization)/1,
                           (initialization)/2, set_options/1, set_inference/1, set_debug/1,
                           set_query_propagation/1, set_current2nextcopy/1]).

% One clause of the model file.
add_clause((:- include(Name)), Model, From:_Line) :- !,
    included_path(From, Name, Path),
    load_file(Path, Model, Problems),
    (   Problems == []
    ->  true
    ;   atomic_list_concat(Problems, '; ', Joined),
        format(string(M), "in the included ~w: ~w", [Name, Joined]),
        throw(model_error(M))
    ).
add_clause((:- Directive), _Model, _Where) :- !,
    (   header_directive(Directive)
    ->  true
    ;   format(string(M), "the directive ~q is not run: a model may have include/1 and the \c
                          dcpf header (use_module, set_options, set_inference, ...)", [Directive]),
        throw(model_error(M))
    ).
add_clause(builtin(Goal), Model, _Where) :- !,
    assertz(ddc_builtin(Model, Goal)).
add_clause((Head:(t+1) ~ Distribution <- Body), Model, Where) :- !,
    check_distribution(Distribution),
    assertz(ddc_clause(Model, transition, Head, Distribution, Body, Where)).
add_clause((Head:(t+1) ~ Distribution := Body), Model, Where) :- !,
    check_distribution(Distribution),
    assertz(ddc_clause(Model, transition, Head, Distribution, Body, Where)).
add_clause((Head:(t+1) <- Body), Model, Where) :- !,
    assertz(ddc_clause(Model, transition_det, Head, none, Body, Where)).
add_clause((Head:(t+1) := Body), Model, Where) :- !,
    assertz(ddc_clause(Model, transition_det, Head, none, Body, Where)).
add_clause((_:T ~ _ <- _), _, _) :- !,
    format(string(M), "a dynamic clause defines its head at t+1, not at ~q", [T]),
    throw(model_error(M)).
add_clause((Head ~ Distribution := Body), Model, Where) :- !,
    check_distribution(Distribution),
    assertz(ddc_clause(Model, static, Head, Distribution, Body, Where)).
add_clause((Head ~ Distribution), Model, Where) :- !,
    check_distribution(Distribution),
    assertz(ddc_clause(Model, static, Head, Distribution, true, Where)).
add_clause((Head := Body), Model, Where) :- !,
    assertz(ddc_clause(Model, static_det, Head, none, Body, Where)).
add_clause((_ <- _), _, _) :- !,
    throw(model_error("'<-' needs a head at t+1 (Head:t+1 <- Body)")).
add_clause(Clause, Model, _Where) :-
    assertz(Model:Clause).

check_distribution(D) :-
    (   var(D)
    ->  throw(model_error("the distribution is a variable"))
    ;   functor(D, Name, Arity),
        (   ddc_distribution(Name/Arity)
        ->  check_arguments(D)
        ;   format(string(M), "unknown distribution ~w/~w (known: ~w)",
                   [Name, Arity, "val/1, finite/1, uniform/1, gaussian/2, indepGaussians/1, beta/2"]),
            throw(model_error(M))
        )
    ).

% What can be checked before the body binds the arguments.
check_arguments(finite(List)) :- is_list(List), !,
    (   forall(member(E, List), (nonvar(E), E = _:_))
    ->  true
    ;   throw(model_error("finite/1 takes a list of Probability:Value"))
    ).
check_arguments(uniform(List)) :- nonvar(List), \+ is_list(List), !,
    throw(model_error("uniform/1 takes a list of values")).
check_arguments(_).
