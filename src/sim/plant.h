/* The verification plant's dynamics (private to src/sim; tests use it for the Jacobian check).
 *
 * Generalized coordinates q = (X, Y, theta, l_0..l_{K-1}) (n = 3 + K), state y = (q, qdot) (2 n). The equations are
 * M(q) qdd = Q(t, q, qdot) - h(q, qdot), derived from the Lagrangian in docs/simulation.md: M and h are the rigid
 * bodies' (sphere body + K point masses), Q collects the actuators, the end stops and every contact. The Jacobian of
 * f = (qdot, qdd) is analytic: d qdd = M^-1 (dQ - dR) with R(q, qdot, qdd) = M qdd + h evaluated at the current qdd.
 * All workspace lives in the struct: evaluation never allocates. */
#ifndef TLDR_SIM_PLANT_H
#define TLDR_SIM_PLANT_H

#include "sim/sim_settings.h"

#define TLDR_PLANT_MAX_N (3 + TLDR_SIM_MAX_RODS)
#define TLDR_PLANT_MAX_CONTACTS (2 + 2 * TLDR_SIM_MAX_RODS)

/* Contact numbering: 0 shell-ground, 1 shell-step, 2 + 2 i tip i-ground, 3 + 2 i tip i-step. */
enum { TLDR_PLANT_SHELL_GROUND = 0, TLDR_PLANT_SHELL_STEP = 1 };
static inline int tldr_plant_tip_ground(int i) { return 2 + 2 * i; }
static inline int tldr_plant_tip_step(int i) { return 3 + 2 * i; }

typedef struct tldr_plant {
    tldr_consistent_params p;
    int K, n, ny, nc; /* rods, coordinates, states, contacts */
    int has_step;
    double m_tot;
    double alpha[TLDR_SIM_MAX_RODS];
    /* resolved laws */
    double n_exp, k_c, c_c, v_eps, k_s, c_s;
    double kp, kd, band, F_max, v_max;
    int force_only;
    /* workspace */
    double sz[TLDR_SIM_MAX_RODS], cz[TLDR_SIM_MAX_RODS];
    double M[TLDR_PLANT_MAX_N * TLDR_PLANT_MAX_N], L[TLDR_PLANT_MAX_N * TLDR_PLANT_MAX_N];
    double A[TLDR_PLANT_MAX_N * 2 * TLDR_PLANT_MAX_N]; /* row-major n x 2n: d(Q - R)/d(q, qdot) */
    double Q[TLDR_PLANT_MAX_N], R[TLDR_PLANT_MAX_N];
} tldr_plant;

/* One contact's state at an evaluation (forces on the robot, world frame). */
typedef struct tldr_plant_contact {
    double gap_m;        /* signed distance (< 0: penetrating); root function */
    double delta_m;      /* penetration max(0, -gap) as used by the law */
    double normal_speed; /* d delta / dt [m/s] (> 0 approaching) */
    double vt_mps;       /* tangential slip speed of the contact point [m/s] */
    double N, T;         /* normal and tangential force [N] */
    double mu;
    double U_J;          /* elastic energy stored [J] */
} tldr_plant_contact;

typedef struct tldr_plant_eval {
    double qdd[TLDR_PLANT_MAX_N];
    tldr_plant_contact c[TLDR_PLANT_MAX_CONTACTS];
    double F[TLDR_SIM_MAX_RODS];      /* actuator force after saturation [N] */
    double F_cmd[TLDR_SIM_MAX_RODS];  /* commanded force before saturation [N] */
    double F_stop[TLDR_SIM_MAX_RODS]; /* end-stop force on the rod coordinate [N] */
    int saturated[TLDR_SIM_MAX_RODS];
    double P_act_W, P_diss_W, P_fric_W; /* actuator power, contact + stop dissipation (<= 0), friction power (<= 0) */
    double U_stop_J;
} tldr_plant_eval;

/* Fills the plant from a validated robot and resolved settings. */
void tldr_plant_init(tldr_plant *pl, const tldr_consistent_params *robot, const tldr_sim_settings *resolved,
                     int has_step);

/* Right-hand side: out->qdd and every diagnostic at state y with setpoints sp[0..K). Returns 0, or -1 if the mass
 * matrix is not positive definite or a value is not finite. */
int tldr_plant_rhs(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, tldr_plant_eval *out);

/* Jacobian of f = (qdot, qdd) with respect to y, column-major ny x ny into J (leading dimension ny). Returns 0 or -1.
 * Also leaves d(Q - R)/d(q, qdot) in pl->A. */
int tldr_plant_jacobian(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, double *J);

/* Generalized net force residual at rest-velocity use: r = Q - h with qdd = 0, rows 0..n-1, and its q-Jacobian
 * (row-major n x n) if dr != NULL (static equilibrium solve). */
int tldr_plant_static_residual(tldr_plant *pl, const double *y, const tldr_sim_setpoint *sp, double *r, double *dr);

/* Signed gaps of every contact (nc entries, as gap_m) into g. */
void tldr_plant_gaps(tldr_plant *pl, const double *y, double *g);

/* Mass matrix M(q) at y, row-major n x n (tests). */
void tldr_plant_mass_matrix(tldr_plant *pl, const double *y, double *M);

/* Kinetic and potential (gravity, datum y = 0) energy [J]. */
void tldr_plant_energy(tldr_plant *pl, const double *y, double *kinetic_J, double *potential_J);

/* Centre of mass [m]. */
void tldr_plant_com(const tldr_plant *pl, const double *y, double *x_cm, double *y_cm);

/* Tip position of rod i [m]. */
void tldr_plant_tip(const tldr_plant *pl, const double *y, int i, double *px, double *py);

/* "shell-ground", "shell-step", "tip 3 ground", ... */
void tldr_plant_contact_name(int c, char *buf, size_t n);

#endif
