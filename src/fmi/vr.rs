//! Value references of every FMU variable, for Rust callers and (through cbindgen, see
//! build.rs) for C/C++ rig software in `include/kingpin_fmu.h`.
//!
//! GENERATED from `src/fmi/variables.rs` by `cargo run --bin fmu-gen -- write`; do not edit.
//! A test fails when this file differs from what the variable table generates.
#![allow(non_upper_case_globals)]

/// zeta_1 (input, Real) [m]: Road height under axle 1, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)
pub const KINGPIN_VR_zeta_1: u32 = 1;

/// zeta_2 (input, Real) [m]: Road height under axle 2, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)
pub const KINGPIN_VR_zeta_2: u32 = 2;

/// zeta_3 (input, Real) [m]: Road height under axle 3, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)
pub const KINGPIN_VR_zeta_3: u32 = 3;

/// zeta_4 (input, Real) [m]: Road height under axle 4, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)
pub const KINGPIN_VR_zeta_4: u32 = 4;

/// zeta_5 (input, Real) [m]: Road height under axle 5, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)
pub const KINGPIN_VR_zeta_5: u32 = 5;

/// zeta_6 (input, Real) [m]: Road height under axle 6, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)
pub const KINGPIN_VR_zeta_6: u32 = 6;

/// F (output, Real) [N]: Dynamic vertical force of the fifth wheel on the semitrailer, positive up, eq. (58)
pub const KINGPIN_VR_F: u32 = 100;

/// z_1 (output, Real) [m]: Generalized coordinate q_1 = z_1, from static equilibrium
pub const KINGPIN_VR_z_1: u32 = 101;

/// z_2 (output, Real) [m]: Generalized coordinate q_2 = z_2, from static equilibrium
pub const KINGPIN_VR_z_2: u32 = 102;

/// z_T (output, Real) [m]: Generalized coordinate q_3 = z_T, from static equilibrium
pub const KINGPIN_VR_z_T: u32 = 103;

/// z_11 (output, Real) [m]: Generalized coordinate q_4 = z_11, from static equilibrium
pub const KINGPIN_VR_z_11: u32 = 104;

/// z_12 (output, Real) [m]: Generalized coordinate q_5 = z_12, from static equilibrium
pub const KINGPIN_VR_z_12: u32 = 105;

/// z_13 (output, Real) [m]: Generalized coordinate q_6 = z_13, from static equilibrium
pub const KINGPIN_VR_z_13: u32 = 106;

/// z_14 (output, Real) [m]: Generalized coordinate q_7 = z_14, from static equilibrium
pub const KINGPIN_VR_z_14: u32 = 107;

/// z_15 (output, Real) [m]: Generalized coordinate q_8 = z_15, from static equilibrium
pub const KINGPIN_VR_z_15: u32 = 108;

/// z_16 (output, Real) [m]: Generalized coordinate q_9 = z_16, from static equilibrium
pub const KINGPIN_VR_z_16: u32 = 109;

/// der(z_1) (output, Real) [m/s]: Velocity of z_1
pub const KINGPIN_VR_der_z_1: u32 = 110;

/// der(z_2) (output, Real) [m/s]: Velocity of z_2
pub const KINGPIN_VR_der_z_2: u32 = 111;

/// der(z_T) (output, Real) [m/s]: Velocity of z_T
pub const KINGPIN_VR_der_z_T: u32 = 112;

/// der(z_11) (output, Real) [m/s]: Velocity of z_11
pub const KINGPIN_VR_der_z_11: u32 = 113;

/// der(z_12) (output, Real) [m/s]: Velocity of z_12
pub const KINGPIN_VR_der_z_12: u32 = 114;

/// der(z_13) (output, Real) [m/s]: Velocity of z_13
pub const KINGPIN_VR_der_z_13: u32 = 115;

/// der(z_14) (output, Real) [m/s]: Velocity of z_14
pub const KINGPIN_VR_der_z_14: u32 = 116;

/// der(z_15) (output, Real) [m/s]: Velocity of z_15
pub const KINGPIN_VR_der_z_15: u32 = 117;

/// der(z_16) (output, Real) [m/s]: Velocity of z_16
pub const KINGPIN_VR_der_z_16: u32 = 118;

/// z_S (output, Real) [m]: Vertical displacement of the tractor centre of mass S, eq. (3)
pub const KINGPIN_VR_z_S: u32 = 119;

/// alpha_S (output, Real) [rad]: Tractor pitch angle, eq. (4)
pub const KINGPIN_VR_alpha_S: u32 = 120;

/// alpha_T (output, Real) [rad]: Semitrailer pitch angle, eq. (5)
pub const KINGPIN_VR_alpha_T: u32 = 121;

/// z_B (output, Real) [m]: Vertical displacement of the fifth wheel / kingpin B
pub const KINGPIN_VR_z_B: u32 = 122;

/// z_3 (output, Real) [m]: Body point above axle 3, eq. (6)
pub const KINGPIN_VR_z_3: u32 = 123;

/// z_4 (output, Real) [m]: Body point above axle 4, eq. (7)
pub const KINGPIN_VR_z_4: u32 = 124;

/// z_5 (output, Real) [m]: Body point above axle 5, eq. (8)
pub const KINGPIN_VR_z_5: u32 = 125;

/// z_6 (output, Real) [m]: Body point above axle 6, eq. (9)
pub const KINGPIN_VR_z_6: u32 = 126;

/// u_1 (output, Real) [m]: Suspension deflection u_1 = z_11 - z_1, eq. (14)
pub const KINGPIN_VR_u_1: u32 = 127;

/// u_2 (output, Real) [m]: Suspension deflection u_2 = z_12 - z_2, eq. (15)
pub const KINGPIN_VR_u_2: u32 = 128;

/// u_3 (output, Real) [m]: Suspension deflection u_3 = z_13 - z_3, eq. (16)
pub const KINGPIN_VR_u_3: u32 = 129;

/// u_4 (output, Real) [m]: Suspension deflection u_4 = z_14 - z_4, eq. (17)
pub const KINGPIN_VR_u_4: u32 = 130;

/// u_5 (output, Real) [m]: Suspension deflection u_5 = z_15 - z_5, eq. (18)
pub const KINGPIN_VR_u_5: u32 = 131;

/// u_6 (output, Real) [m]: Suspension deflection u_6 = z_16 - z_6, eq. (19)
pub const KINGPIN_VR_u_6: u32 = 132;

/// u_11 (output, Real) [m]: Tire deflection u_11 = zeta_1 - z_11, eq. (20)
pub const KINGPIN_VR_u_11: u32 = 133;

/// u_12 (output, Real) [m]: Tire deflection u_12 = zeta_2 - z_12, eq. (21)
pub const KINGPIN_VR_u_12: u32 = 134;

/// u_13 (output, Real) [m]: Tire deflection u_13 = zeta_3 - z_13, eq. (22)
pub const KINGPIN_VR_u_13: u32 = 135;

/// u_14 (output, Real) [m]: Tire deflection u_14 = zeta_4 - z_14, eq. (23)
pub const KINGPIN_VR_u_14: u32 = 136;

/// u_15 (output, Real) [m]: Tire deflection u_15 = zeta_5 - z_15, eq. (24)
pub const KINGPIN_VR_u_15: u32 = 137;

/// u_16 (output, Real) [m]: Tire deflection u_16 = zeta_6 - z_16, eq. (25)
pub const KINGPIN_VR_u_16: u32 = 138;

/// road_1 (output, Real) [m]: Road height applied under axle 1
pub const KINGPIN_VR_road_1: u32 = 139;

/// road_2 (output, Real) [m]: Road height applied under axle 2
pub const KINGPIN_VR_road_2: u32 = 140;

/// road_3 (output, Real) [m]: Road height applied under axle 3
pub const KINGPIN_VR_road_3: u32 = 141;

/// road_4 (output, Real) [m]: Road height applied under axle 4
pub const KINGPIN_VR_road_4: u32 = 142;

/// road_5 (output, Real) [m]: Road height applied under axle 5
pub const KINGPIN_VR_road_5: u32 = 143;

/// road_6 (output, Real) [m]: Road height applied under axle 6
pub const KINGPIN_VR_road_6: u32 = 144;

/// F_total (output, Real) [N]: Total vertical force of the fifth wheel on the semitrailer, F_stat + F, positive up
pub const KINGPIN_VR_F_total: u32 = 200;

/// f_1 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 1 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_1: u32 = 301;

/// f_2 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 2 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_2: u32 = 302;

/// f_3 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 3 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_3: u32 = 303;

/// f_4 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 4 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_4: u32 = 304;

/// f_5 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 5 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_5: u32 = 305;

/// f_6 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 6 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_6: u32 = 306;

/// f_7 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 7 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_7: u32 = 307;

/// f_8 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 8 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_8: u32 = 308;

/// f_9 (calculatedParameter, Real) [Hz]: Undamped natural frequency number 9 (ascending), eqs. (71)-(73)
pub const KINGPIN_VR_f_9: u32 = 309;

/// F_stat (calculatedParameter, Real) [N]: Static load of the fifth wheel on the semitrailer, positive up
pub const KINGPIN_VR_F_stat: u32 = 310;

/// sigma_F (calculatedParameter, Real) [N]: Standard deviation of F from the spectral analysis for the current v and road, eq. (68)
pub const KINGPIN_VR_sigma_F: u32 = 311;

/// F_max (calculatedParameter, Real) [N]: F_stat + 3 sigma_F, eq. (70)
pub const KINGPIN_VR_F_max: u32 = 312;

/// F_min (calculatedParameter, Real) [N]: F_stat - 3 sigma_F, eq. (70)
pub const KINGPIN_VR_F_min: u32 = 313;

/// DEL_dirlik (calculatedParameter, Real) [N]: Damage-equivalent load range (Dirlik 1985) of F for the current v and road: (sum n dF^k / N_ref)^(1/k) with k = k_SN over the cycles of T_DEL (docs/fatigue.md)
pub const KINGPIN_VR_DEL_dirlik: u32 = 314;

/// m_S (parameter, Real) [kg]: Tractor body mass
pub const KINGPIN_VR_m_S: u32 = 1000;

/// m_T (parameter, Real) [kg]: Semitrailer body mass
pub const KINGPIN_VR_m_T: u32 = 1001;

/// I_S (parameter, Real) [kg.m2]: Tractor body pitch moment of inertia about S
pub const KINGPIN_VR_I_S: u32 = 1002;

/// I_T (parameter, Real) [kg.m2]: Semitrailer body pitch moment of inertia about T
pub const KINGPIN_VR_I_T: u32 = 1003;

/// m_11 (parameter, Real) [kg]: Unsprung mass of tractor axle 1
pub const KINGPIN_VR_m_11: u32 = 1004;

/// m_12 (parameter, Real) [kg]: Unsprung mass of tractor axle 2
pub const KINGPIN_VR_m_12: u32 = 1005;

/// m_13 (parameter, Real) [kg]: Unsprung mass of tractor axle 3
pub const KINGPIN_VR_m_13: u32 = 1006;

/// m_14 (parameter, Real) [kg]: Unsprung mass of semitrailer axle 4
pub const KINGPIN_VR_m_14: u32 = 1007;

/// m_15 (parameter, Real) [kg]: Unsprung mass of semitrailer axle 5
pub const KINGPIN_VR_m_15: u32 = 1008;

/// m_16 (parameter, Real) [kg]: Unsprung mass of semitrailer axle 6
pub const KINGPIN_VR_m_16: u32 = 1009;

/// k_1 (parameter, Real) [N/m]: Suspension stiffness, axle 1
pub const KINGPIN_VR_k_1: u32 = 1010;

/// k_2 (parameter, Real) [N/m]: Suspension stiffness, axle 2
pub const KINGPIN_VR_k_2: u32 = 1011;

/// k_3 (parameter, Real) [N/m]: Suspension stiffness, axle 3
pub const KINGPIN_VR_k_3: u32 = 1012;

/// k_4 (parameter, Real) [N/m]: Suspension stiffness, axle 4
pub const KINGPIN_VR_k_4: u32 = 1013;

/// k_5 (parameter, Real) [N/m]: Suspension stiffness, axle 5
pub const KINGPIN_VR_k_5: u32 = 1014;

/// k_6 (parameter, Real) [N/m]: Suspension stiffness, axle 6
pub const KINGPIN_VR_k_6: u32 = 1015;

/// k_11 (parameter, Real) [N/m]: Tire radial stiffness, axle 1
pub const KINGPIN_VR_k_11: u32 = 1016;

/// k_12 (parameter, Real) [N/m]: Tire radial stiffness, axle 2
pub const KINGPIN_VR_k_12: u32 = 1017;

/// k_13 (parameter, Real) [N/m]: Tire radial stiffness, axle 3
pub const KINGPIN_VR_k_13: u32 = 1018;

/// k_14 (parameter, Real) [N/m]: Tire radial stiffness, axle 4
pub const KINGPIN_VR_k_14: u32 = 1019;

/// k_15 (parameter, Real) [N/m]: Tire radial stiffness, axle 5
pub const KINGPIN_VR_k_15: u32 = 1020;

/// k_16 (parameter, Real) [N/m]: Tire radial stiffness, axle 6
pub const KINGPIN_VR_k_16: u32 = 1021;

/// c_1 (parameter, Real) [N.s/m]: Suspension damping, axle 1
pub const KINGPIN_VR_c_1: u32 = 1022;

/// c_2 (parameter, Real) [N.s/m]: Suspension damping, axle 2
pub const KINGPIN_VR_c_2: u32 = 1023;

/// c_3 (parameter, Real) [N.s/m]: Suspension damping, axle 3
pub const KINGPIN_VR_c_3: u32 = 1024;

/// c_4 (parameter, Real) [N.s/m]: Suspension damping, axle 4
pub const KINGPIN_VR_c_4: u32 = 1025;

/// c_5 (parameter, Real) [N.s/m]: Suspension damping, axle 5
pub const KINGPIN_VR_c_5: u32 = 1026;

/// c_6 (parameter, Real) [N.s/m]: Suspension damping, axle 6
pub const KINGPIN_VR_c_6: u32 = 1027;

/// c_11 (parameter, Real) [N.s/m]: Tire radial damping, axle 1
pub const KINGPIN_VR_c_11: u32 = 1028;

/// c_12 (parameter, Real) [N.s/m]: Tire radial damping, axle 2
pub const KINGPIN_VR_c_12: u32 = 1029;

/// c_13 (parameter, Real) [N.s/m]: Tire radial damping, axle 3
pub const KINGPIN_VR_c_13: u32 = 1030;

/// c_14 (parameter, Real) [N.s/m]: Tire radial damping, axle 4
pub const KINGPIN_VR_c_14: u32 = 1031;

/// c_15 (parameter, Real) [N.s/m]: Tire radial damping, axle 5
pub const KINGPIN_VR_c_15: u32 = 1032;

/// c_16 (parameter, Real) [N.s/m]: Tire radial damping, axle 6
pub const KINGPIN_VR_c_16: u32 = 1033;

/// L_1S (parameter, Real) [m]: Horizontal distance from point 1 (axle 1) to S
pub const KINGPIN_VR_L_1S: u32 = 1034;

/// L_S2 (parameter, Real) [m]: Horizontal distance from S to point 2 (axle 2)
pub const KINGPIN_VR_L_S2: u32 = 1035;

/// L_23 (parameter, Real) [m]: Horizontal distance from point 2 to point 3
pub const KINGPIN_VR_L_23: u32 = 1036;

/// L_SB (parameter, Real) [m]: Horizontal distance from S to the kingpin B
pub const KINGPIN_VR_L_SB: u32 = 1037;

/// L_B4 (parameter, Real) [m]: Horizontal distance from B to point 4 (axle 4)
pub const KINGPIN_VR_L_B4: u32 = 1038;

/// L_4T (parameter, Real) [m]: Horizontal distance from point 4 to T (negative: T is ahead of axle 4)
pub const KINGPIN_VR_L_4T: u32 = 1039;

/// L_T5 (parameter, Real) [m]: Horizontal distance from T to point 5 (axle 5)
pub const KINGPIN_VR_L_T5: u32 = 1040;

/// L_56 (parameter, Real) [m]: Horizontal distance from point 5 to point 6
pub const KINGPIN_VR_L_56: u32 = 1041;

/// v (parameter, Real) [m/s]: Forward speed
pub const KINGPIN_VR_v: u32 = 1042;

/// l_op (parameter, Real) [m]: Half-length of the tire footprint, eq. (64)
pub const KINGPIN_VR_l_op: u32 = 1043;

/// g (parameter, Real) [m/s2]: Gravitational acceleration (static load F_stat only)
pub const KINGPIN_VR_g: u32 = 1044;

/// S_d0 (parameter, Real) [m3/rad]: Road PSD S_d(Omega_0), eq. (63); default ISO 8608 class C; 0 = take it from road_class (4^(k-1)e-6 m3/rad)
pub const KINGPIN_VR_S_d0: u32 = 1045;

/// Omega_0 (parameter, Real) [rad/m]: Reference angular spatial frequency
pub const KINGPIN_VR_Omega_0: u32 = 1046;

/// w (parameter, Real) [1]: Road waviness exponent
pub const KINGPIN_VR_w: u32 = 1047;

/// L_min (parameter, Real) [m]: Shortest road wavelength
pub const KINGPIN_VR_L_min: u32 = 1048;

/// L_max (parameter, Real) [m]: Longest road wavelength
pub const KINGPIN_VR_L_max: u32 = 1049;

/// f_max (parameter, Real) [Hz]: Upper frequency of the spectral band for sigma_F and the road generator
pub const KINGPIN_VR_f_max: u32 = 1100;

/// df (parameter, Real) [Hz]: Line spacing of the periodic road realization (road_source 3 with mode 2 or road_generator 2); it repeats after 1/df, refined to 1/(stopTime - startTime) when that is longer
pub const KINGPIN_VR_df: u32 = 1101;

/// k_SN (parameter, Real) [1]: S-N exponent k of N dF^k = C (ranges) for DEL_dirlik
pub const KINGPIN_VR_k_SN: u32 = 1102;

/// N_ref (parameter, Real) [1]: Reference cycle count of DEL_dirlik (the DEL does that damage in N_ref cycles)
pub const KINGPIN_VR_N_ref: u32 = 1103;

/// T_DEL (parameter, Real) [s]: Duration whose cycles DEL_dirlik counts
pub const KINGPIN_VR_T_DEL: u32 = 1104;

/// road_source (parameter, Integer): 1 = six inputs zeta_1..zeta_6; 2 = zeta_1 only, delayed to axles 2-6 by eqs. (26)-(30); 3 = internal seeded ISO 8608 generator
pub const KINGPIN_VR_road_source: u32 = 2000;

/// road_class (parameter, Integer): ISO 8608 road class 1..8 = A..H (used when S_d0 = 0)
pub const KINGPIN_VR_road_class: u32 = 2001;

/// seed (parameter, Integer): Seed of the road generator (road_source 3, mode 2)
pub const KINGPIN_VR_seed: u32 = 2002;

/// mode (parameter, Integer): 1 = time-domain integration; 2 = spectral IDFT playback
pub const KINGPIN_VR_mode: u32 = 2003;

/// road_generator (parameter, Integer): Generated road of mode 1 (road_source 3): 1 = streaming overlap-add of independent seeded blocks, never repeats; 2 = the periodic line spectrum of mode 2 (period 1/df)
pub const KINGPIN_VR_road_generator: u32 = 2004;
