:- module(params,
          [ param/2,                    % ?Name, ?Value
            param_source/2              % ?Name, ?Source
          ]).

/** <module> Every constant of the EOS, with its source

Each constant is one constant/3 fact: its name, its value and where it comes
from, either the thesis (Listing, Table, Equation or section, with the line
of `seeds/000_d9b90850dc172b64.txt`) or "assumed: why".  Every constant
here has a row in `docs/fidelity.md` under "Constants" (a test checks it).

Lengths are in the thesis's units (the fingers' links are 20, 50 and 50
units long), angles in degrees.
*/

%!  param(?Name, ?Value) is nondet.
%
%   Value is the value of the constant Name.

param(Name, Value) :-
    constant(Name, Value, _).

%!  param_source(?Name, ?Source) is nondet.
%
%   Source is the string that says where the constant Name comes from.

param_source(Name, Source) :-
    constant(Name, _, Source).

%   constant(Name, Value, Source)

% --- The simulated hand (Chapter 3) ---------------------------------------
constant(wrist_radius, 40,
         "Section 3.1, seed line 1777: wrist_radius R = 40").
constant(org_f1, [0, -15, 40],
         "Listing 16, seed line 1798").
constant(org_f2, [0, 15, 40],
         "Listing 16, seed line 1799").
constant(org_f3, [0, 0, -40],
         "Listing 16, seed line 1800").
constant(f1_links, [20, 50, 50],
         "Listing 17, seed line 1825").
constant(f2_links, [20, 50, 50],
         "Listing 17, seed line 1825").
constant(f3_links, [20, 50, 50],
         "Listing 17, seed line 1825").

% --- The rating system (Section 2.4) ---------------------------------------
constant(weight, [0.30, 0.70],
         "Chapter 5 (Section 5.1): the weights of every experiment unless varied").
