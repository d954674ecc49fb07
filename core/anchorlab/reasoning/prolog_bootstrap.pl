% Predicates the C++ side of anchorlab's embedded SWI-Prolog calls (reasoning/prolog_engine.cpp).
% Loaded once per process from the text compiled into the binary.
:- module(anchorlab_bootstrap, [anchorlab_consult/2, anchorlab_solutions/4,
                                anchorlab_numbers/4]).

:- dynamic collected/1.

% While a file loads, errors and warnings are collected instead of printed, each one line as
% SWI-Prolog words it ("/path/model.pl:12:8: Syntax error: Operator expected").
:- multifile user:message_hook/3.
:- dynamic collecting/0.
user:message_hook(Term, Kind, Lines) :-
    collecting,
    memberchk(Kind, [error, warning]),
    message_text(Term, Lines, Text),
    assertz(collected(Text)).

message_text(_Term, Lines, Text) :-
    with_output_to(string(Raw), print_message_lines(current_output, '', Lines)),
    split_string(Raw, "\n", " \t", Parts),
    exclude(==(""), Parts, NonEmpty),
    atomic_list_concat(NonEmpty, ' ', Atom),
    atom_string(Atom, Text).

%!  anchorlab_consult(+File, -Problems) is det.
%   Loads File; Problems is the list of error and warning lines (strings), empty when clean.
anchorlab_consult(File, Problems) :-
    retractall(collected(_)),
    setup_call_cleanup(assertz(collecting),
                       catch(load_files(File, [if(true)]), E, record_exception(E)),
                       retractall(collecting)),
    findall(T, retract(collected(T)), Problems).

record_exception(E) :-
    exception_text(E, Text),
    assertz(collected(Text)).

%!  anchorlab_solutions(+GoalText, +Limit, -Rows, -Error) is det.
%   Rows: up to Limit solutions of GoalText, each a list Name-ValueText over its named, bound
%   variables (values written quoted). Error: "" or the one-line message of an exception.
anchorlab_solutions(GoalText, Limit, Rows, Error) :-
    catch(( term_string(Goal, GoalText, [variable_names(Names)]),
            findall(Row, (limit(Limit, call(Goal)), row(Names, Row)), Rows),
            Error = ""
          ),
          E,
          ( Rows = [], exception_text(E, Error) )).

%!  anchorlab_numbers(+GoalText, +Name, -Numbers, -Error) is det.
%   Numbers: the flat list of numbers (nan allowed) that the first solution of GoalText binds
%   to its variable Name, as floats. Error: "" or the one-line message of an exception, or of
%   a goal that fails or binds Name to something else.
anchorlab_numbers(GoalText, Name, Numbers, Error) :-
    catch(( term_string(Goal, GoalText, [variable_names(Names)]),
            (   memberchk(Name=Value, Names)
            ->  true
            ;   throw(error(existence_error(variable, Name), _))
            ),
            (   once(Goal)
            ->  true
            ;   throw(error(goal_failed(GoalText), _))
            ),
            (   is_list(Value), maplist(number, Value)
            ->  maplist(as_float, Value, Numbers)
            ;   throw(error(type_error(list_of_numbers, Value), _))
            ),
            Error = ""
          ),
          E,
          ( Numbers = [], exception_text(E, Error) )).

as_float(X, F) :- ( float(X) -> F = X ; F is float(X) ).

% Variables left unbound, and those named _Like this (Prolog's "don't care"), say nothing.
row(Names, Row) :-
    findall(Name-Text,
            ( member(Name=Value, Names),
              nonvar(Value),
              \+ sub_atom(Name, 0, _, _, '_'),
              term_string(Value, Text, [quoted(true)]) ),
            Row).

% SWI-Prolog's own wording of an exception, on one line.
exception_text(E, Text) :-
    (   catch('$messages':translate_message(E, Lines, []), _, fail)
    ->  message_text(E, Lines, Text)
    ;   term_string(E, Text)
    ).
