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

% --- EP1 (Section 4.1) ------------------------------------------------------
constant(probe_radius, 1.0,
         "Section 4.1.1, seed line 2235: hard hemispherical fingertip of radius 1").
constant(ep1_roll, 0.5,
         "assumed: arc length of each EP1 roll; a short local roll (the fingertip turns about 30 degrees), the thesis gives none").
constant(ep1_noise, 0.001,
         "assumed: sigma of the measured arc length and rolling angle, 'constant, low' (Section 4.1.1); about 0.003 curvature error, so R=30 reads sphere 99.9% of probes, R=100 62%").
constant(r_max, 150.0,
         "assumed: the 'max' of Equations (11)-(15); about 4x the largest graspable radius (Section 5.5), 1/150 about 2.3 sigma of the EP1 error").
constant(sphere_ratio, 1.5,
         "assumed: the 'approximately equal' of Equation (11), larger/smaller radius at most 1.5").
