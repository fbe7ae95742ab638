:- module(haptic_params,
          [ haptic_param/2,             % ?Name, ?Value
            haptic_constant/3,          % ?Name, ?Value, ?Source
            haptic_constants/1          % -Pairs
          ]).

/** <module> The constants of the control basis (seed 002)

One haptic_constant/3 fact per constant: its name, its value and its
source, a line of `seeds/002_bf6e54dbd21aead3.txt` or "assumed: why".
Lengths are millimetres, forces newtons, angles degrees.  The Python side
(`eos_bridge/haptic/`) reads every value from here; `docs/fidelity.md`
(seed 002) lists the same constants.
*/

%!  haptic_param(?Name, ?Value) is nondet.
%
%   Value is the value of the constant Name.

haptic_param(Name, Value) :-
    haptic_constant(Name, Value, _).

%!  haptic_constants(-Pairs) is det.
%
%   Pairs is every Name-Value, in file order.

haptic_constants(Pairs) :-
    findall(Name-Value, haptic_constant(Name, Value, _), Pairs).

%!  haptic_constant(?Name, ?Value, ?Source) is nondet.
%
%   The constants, with their sources.

% --- sensing (Section 2.2) ----------------------------------------------------
haptic_constant(normal_error_sd, 2.5,
    "Table 1 (seed lines 197-204): force direction error 2.38-2.84 degrees, about 2.5; taken as the standard deviation of the sensed normal's angle").
haptic_constant(force_error_sd, 0.025,
    "Table 1 (seed lines 197-204): force magnitude error 0.024-0.028 N, about 0.025 N on the unit normal force").
haptic_constant(background_sd, 0.0013,
    "Section 2.2.5 (seed line 234): background noise 0.00133 N, per force component").
% --- the wrench residual and Φ1 ------------------------------------------------
haptic_constant(moment_length, 30.0,
    "assumed: the length that makes a moment (N mm) comparable with a force in the wrench residual; about the half-width of the seed's objects (radius 35, triangle 60, square 62)").
haptic_constant(gain, 60.0,
    "assumed: Phi1's gain eta (mm^2 per unit of d eps/du); below 2/(largest Hessian eigenvalue of eps_w on a face, about 8k/lambda^2), so a step never raises eps_w on a polygon's face").
haptic_constant(max_step, 4.0,
    "assumed: the largest contact displacement of one probe (mm), a few fingertip widths of the Brock sensor's 5 mm tip").
haptic_constant(converged_step, 0.3,
    "assumed: Phi1 has converged when every contact's step stays below this (mm) for converged_probes probes; above the steps the sensed normals' noise alone makes near an equilibrium (about 0.1 mm)").
haptic_constant(converged_probes, 3,
    "assumed: the probes in a row below converged_step (one noisy small step is not convergence)").
haptic_constant(max_probes, 120,
    "assumed: a trial's limit; Table 5's trials average 5.6-13 probes, the seed's Figure 20 run converges at t = 87 (seed line 451)").
haptic_constant(interpolation_steps, 4,
    "assumed: Section 3.1.2's first-order interpolation (seed line 336) inserts this many states between two probes (Table 5: 2.5-8.4 states per probe)").
haptic_constant(random_step, 12.0,
    "assumed: Section 4.1's random compensatory action re-places each contact uniformly within this (mm) of where Phi1 put it, past a vertex if it lands there (a finger placed anew, not slid); three max_steps").
% --- the phase plane (Section 3.1.3) -------------------------------------------
haptic_constant(grid_eps, [-6.0, 1.0, 0.1],
    "assumed: the cells of log10 eps_w, from -6 to 1 in tenths of a decade (the seed does not give its grid)").
haptic_constant(grid_rate, [-7.0, 0.0, 0.1],
    "assumed: the cells of log10 |d eps_w/dt| (per probe), from -7 to 0 in tenths of a decade, one row set per sign").
haptic_constant(similarity_dot, 0.99,
    "Section 4 (seed line 395): two cells match when the inner product of their normalised gradients exceeds 0.99").
haptic_constant(similarity_gradient, control,
    "assumed: the 'normalised control gradient' of a cell (Section 3.1.3) is Phi1's gradient d eps_w/du over the contacts, normalised, its components sorted (contacts have no identity across objects), averaged over the cell's visits; the other reading, phase, is the trace's direction in the phase plane").
haptic_constant(mu_max, 10.0,
    "assumed: a grasp needing more friction than this is reported as needing infinite friction (no force closure)").
% --- recognition and compensation (Sections 3.2, 4) ------------------------------
haptic_constant(match_radius, 1,
    "assumed: a state matches a model when a cell within this many cells (each axis) is occupied").
haptic_constant(miss_allowance, 2,
    "assumed: a candidate stays consistent until more than this many states of the trace have missed its model").
haptic_constant(mu_task, 0.1,
    "Section 4.2 (seed line 444): mu_task = 0.1 in Figure 20").
% --- the objects -------------------------------------------------------------
haptic_constant(cylinder_diameter, 70.0,
    "Section 3.1.3 (seed line 340): a cylinder 70 mm in diameter, 137 mm tall").
haptic_constant(triangle_base, 60.0,
    "Section 3.1.3 (seed line 340): the triangular prism's 60 mm base, taken as the side of a regular triangle (the bases are 'approximately regular polygons')").
haptic_constant(square_base, 62.0,
    "Section 3.1.3 (seed line 340): the square prism's 62 mm base, taken as its side").
haptic_constant(corner_radius, 8.0,
    "assumed: the corner radius of Figure 11's regular triangle with rounded corners (a side of 60)").
haptic_constant(trials_per_model, 200,
    "assumed: the trials of one model in `eos haptic reproduce`; Table 5's models had 12-30 trials on the robot, a simulation affords more").
