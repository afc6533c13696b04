/* rfo.h: the C API of the rack force observer core (rfo-core) for ECU integrators.
 * Generated from rfo-ecu/src/capi.rs by its tests (RFO_WRITE_HEADER=1 cargo test -p rfo-ecu
 * rewrites it; the test fails when it differs). Units SI; see docs/ecu.md.
 *
 * Use: static rfo_observer obs; rfo_params p; rfo_params_nominal(&p); adjust p;
 * rfo_init(&obs, &p, msg, sizeof msg); then every T_s: rfo_step(&obs, &in, &out).
 * No allocation; every function refuses null pointers (RFO_NULL_POINTER) and
 * rfo_step an observer never initialised (RFO_NOT_INITIALISED). */
#ifndef RFO_H
#define RFO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bytes of an observer's storage (rfo_observer_size() tells what this target uses). */
#define RFO_OBSERVER_BYTES 24576
/* Bytes of an observer whose gain tables are a constant in flash (rfo_init_tables). */
#define RFO_OBSERVER_FLASH_BYTES 5120
/* Doubles of the extended observer's gain tables; their magic. */
#define RFO_TABLE_WORDS 2112
#define RFO_TABLES_MAGIC 0x52464f5f54424c31ull
/* Bytes of an f32 observer (its gain tables in flash, floats); its tables' magic. */
#define RFO_OBSERVER_F32_BYTES 3072
#define RFO_TABLES_F32_MAGIC 0x52464f5f54425331ull
/* Bytes of the grip estimate's storage (rfo_grip_size() tells what this target uses). */
#define RFO_GRIP_BYTES 1280
/* Bytes of the f32 grip estimate's storage (rfo_grip_f32_size()). */
#define RFO_GRIP_F32_BYTES 640

#define RFO_OK (0) /* done */
#define RFO_EVENT (1) /* rfo_step: a fault episode began or ended at this sample */
#define RFO_NULL_POINTER (-1) /* a pointer argument is null */
#define RFO_NOT_INITIALISED (-2) /* rfo_step before a successful rfo_init */
#define RFO_BAD_PARAMETERS (-3) /* rfo_init refused the parameters (see its message) */
#define RFO_NOT_FINITE (-4) /* rfo_step: the estimate is no longer finite; re-initialise */
#define RFO_BAD_TABLES (-5) /* rfo_init_tables: not the tables of these parameters */

/* The parameters: the RackForceObserver FMU's, same names, units and nominal values. */
typedef struct rfo_params {
    double m_r; /* kg */
    double J_wh; /* kg.m2 */
    double i_li0; /* rad/m */
    double J_ba; /* kg.m2 */
    double i_sc; /* rad/m */
    double J_ro; /* kg.m2 */
    double i_be; /* 1 */
    double i_pi; /* rad/m */
    double T_c_1m; /* N.m */
    double T_s_1m; /* N.m */
    double omega_s_1m; /* rad/s */
    double omega_96_1m; /* rad/s */
    double b_1m; /* N.m.s/rad */
    double omega_dz; /* rad/s */
    double tau_em; /* s */
    double T_t; /* s */
    double friction_compensation; /* 0 or 1, or a count */
    double T_s; /* s */
    double angle_only; /* 0 or 1, or a count */
    double sigma_w_phi; /* rad */
    double sigma_w_omega; /* rad/s */
    double sigma_w_F; /* N */
    double sigma_v_phi; /* rad */
    double sigma_v_omega; /* rad/s */
    double observer_model; /* 0 or 1, or a count */
    double c_sc; /* N/m */
    double b_sc; /* N.s/m */
    double c_be; /* N.m/rad */
    double b_be; /* N.m.s/rad */
    double F_c_r; /* N */
    double F_s_r; /* N */
    double v_s_r; /* m/s */
    double v_96_r; /* m/s */
    double b_r; /* N.s/m */
    double T_c_ba; /* N.m */
    double T_s_ba; /* N.m */
    double omega_s_ba; /* rad/s */
    double omega_96_ba; /* rad/s */
    double b_ba; /* N.m.s/rad */
    double T_c_ro; /* N.m */
    double T_s_ro; /* N.m */
    double omega_s_ro; /* rad/s */
    double omega_96_ro; /* rad/s */
    double b_ro; /* N.m.s/rad */
    double sigma_w_xm; /* m */
    double sigma_w_vm; /* m/s */
    double sigma_w_xr; /* m */
    double sigma_w_vr; /* m/s */
    double sigma_w_Fr; /* N */
    double sigma_w_dFr; /* N/s */
    double sigma_v_omega_2; /* rad/s */
    double adapt_friction; /* 0 or 1, or a count */
    double adapt_gain; /* 1 */
    double adapt_window; /* s */
    double sigma_v_phi_2; /* rad */
    double beta_Fr; /* 1/s */
    double beta_dFr; /* 1/s */
    double sigma_v_stick; /* m/s */
    double fault_detection; /* 0 or 1, or a count */
    double T_em_range; /* N.m */
    double T_sen_range; /* N.m */
    double omega_ro_range; /* rad/s */
    double consistency_bound; /* rad */
    double T_sen_rate_max; /* N.m/s */
    double T_sen_noise_max; /* N.m */
    double frozen_time; /* s */
    double nis_max; /* 1 */
    double nis_mean_max; /* 1 */
    double recovery_time; /* s */
    double fault_decay; /* s */
    double learn_gear; /* 0 or 1, or a count */
    double learn_memory; /* s */
    double learn_settle; /* s */
    double learn_residual; /* N */
    double learn_confidence_min; /* 1 */
    double sigma_v_load; /* N */
    double friction_scale_start; /* 1 */
    double load_k_x_start; /* N/m */
    double load_k_x3_start; /* N/m3 */
    double load_k_ay_start; /* N.s2/m */
    double load_k_yaw_start; /* N.s2/rad */
    double load_b_start; /* N.s/m */
    double learn_filter; /* s */
    double load_k_r_start; /* N.s/rad */
    double learn_balance_time; /* s */
    double learn_speed; /* m/s */
    double inertia_scale_start; /* 1 */
    double learn_inertia; /* 0 or 1, or a count */
    double mode_filter; /* 0 or 1, or a count */
    double mode_frequency_start; /* Hz */
    double learn_stiffness; /* 0 or 1, or a count */
    double stiffness_scale_start; /* 1 */
    double friction_scale_sd_start; /* 1 */
    double sigma_v_load_bench; /* N */
    double stick_smoothing; /* 0 or 1, or a count */
} rfo_params;

/* The grip estimate's parameters: the FMU's, same names, units and nominal values. */
typedef struct rfo_grip_params {
    double grip_estimation; /* 0 or 1 */
    double m_veh; /* kg */
    double I_z_veh; /* kg.m2 */
    double l_f; /* m */
    double l_r; /* m */
    double n_c; /* m */
    double n_p0; /* m */
    double k_w; /* N.m/rad */
    double i_li2; /* rad/m3 */
    double grip_filter; /* s */
    double grip_delay; /* s */
    double trail_memory; /* s */
    double mu_start; /* 1 */
    double trail_scale_start; /* 1 */
    double turn_damping; /* N.m2/rad */
    double learn_trail_peak; /* 0 or 1 */
    double trail_peak_start; /* 1 */
} rfo_grip_params;

typedef struct rfo_inputs {
    double T_em; /* N.m: motor torque the ECU commands */
    double T_sen; /* N.m: torque sensor */
    double phi_ro; /* rad: rotor angle */
    double omega_ro; /* rad/s: rotor speed */
    double v_x; /* m/s: vehicle speed (0: no vehicle signals) */
    double a_y; /* m/s^2: lateral acceleration */
    double omega_z; /* rad/s: yaw rate */
} rfo_inputs;

typedef struct rfo_outputs {
    double F_r_est; /* N: the rack force estimate */
    double phi_ro_est; /* rad */
    double omega_ro_est; /* rad/s */
    double T_f_est; /* N.m: friction removed, at the rotor */
    double x_r_est; /* m */
    double v_r_est; /* m/s */
    double F_f_est; /* N: rack friction */
    double learned[8]; /* friction_scale, load_k_x, load_k_x3, load_k_ay, load_k_yaw, load_b, load_k_r, inertia_scale */
    double F_r_load; /* N: the load model's prediction */
    double learn_updates; /* samples learned from */
    double load_share; /* 1: the vehicle path's share */
    double learn_confidence; /* 1 */
    double mode_frequency; /* Hz: the gear's mode the estimate is notched at (0: off) */
    double stiffness_scale; /* 1: the screw's and belt's stiffness in use / the model's */
    double friction_scale_sd; /* 1: the learned friction scale's standard deviation */
    double nis; /* 1: normalised innovation squared */
    uint32_t estimate_valid; /* 1 while the checks trust the estimate */
    uint32_t fault_code; /* the checks that fired in the current episode (bits) */
} rfo_outputs;

/* The f32 observer's signals (rfo_init_tables_f32): the same fields in float. */
typedef struct rfo_inputs_f32 {
    float T_em; /* N.m: motor torque the ECU commands */
    float T_sen; /* N.m: torque sensor */
    float phi_ro; /* rad: rotor angle */
    float omega_ro; /* rad/s: rotor speed */
    float v_x; /* m/s: vehicle speed (0: no vehicle signals) */
    float a_y; /* m/s^2: lateral acceleration */
    float omega_z; /* rad/s: yaw rate */
    float phi_ro_base; /* rad: the angle's coarse part (2 pi turns); the angle is phi_ro_base + phi_ro */
} rfo_inputs_f32;

typedef struct rfo_outputs_f32 {
    float F_r_est; /* N: the rack force estimate */
    float phi_ro_est; /* rad */
    float omega_ro_est; /* rad/s */
    float T_f_est; /* N.m: friction removed, at the rotor */
    float x_r_est; /* m */
    float v_r_est; /* m/s */
    float F_f_est; /* N: rack friction */
    float learned[8]; /* friction_scale, load_k_x, load_k_x3, load_k_ay, load_k_yaw, load_b, load_k_r, inertia_scale */
    float F_r_load; /* N: the load model's prediction */
    float learn_updates; /* samples learned from */
    float load_share; /* 1: the vehicle path's share */
    float learn_confidence; /* 1 */
    float mode_frequency; /* Hz: the gear's mode the estimate is notched at (0: off) */
    float stiffness_scale; /* 1: the screw's and belt's stiffness in use / the model's */
    float friction_scale_sd; /* 1: the learned friction scale's standard deviation */
    float nis; /* 1: normalised innovation squared */
    uint32_t estimate_valid; /* 1 while the checks trust the estimate */
    uint32_t fault_code; /* the checks that fired in the current episode (bits) */
} rfo_outputs_f32;

typedef struct rfo_grip_outputs {
    double grip_utilisation; /* 1: the front axle's friction utilisation */
    double mu_est; /* 1: the road's friction coefficient estimate */
    double grip_confidence; /* 1: how far mu is observable now */
    double f_yf_est; /* N: the front axle's lateral force */
    double trail_est; /* m: the total trail read */
    double trail_scale; /* 1: the trail level learned */
    double trail_peak; /* 1: the tyre's trail ratio at its force's peak */
} rfo_grip_outputs;

/* The f32 grip estimate's outputs (rfo_grip_step_f32): the same fields in float. */
typedef struct rfo_grip_outputs_f32 {
    float grip_utilisation; /* 1: the front axle's friction utilisation */
    float mu_est; /* 1: the road's friction coefficient estimate */
    float grip_confidence; /* 1: how far mu is observable now */
    float f_yf_est; /* N: the front axle's lateral force */
    float trail_est; /* m: the total trail read */
    float trail_scale; /* 1: the trail level learned */
    float trail_peak; /* 1: the tyre's trail ratio at its force's peak */
} rfo_grip_outputs_f32;

/* An observer's storage, owned by the caller (static RAM on an ECU). */
typedef struct rfo_observer {
    uint64_t words[RFO_OBSERVER_BYTES / 8];
} rfo_observer;

/* An observer whose gain tables are a constant (rfo_init_tables), owned by the caller. */
typedef struct rfo_observer_flash {
    uint64_t words[RFO_OBSERVER_FLASH_BYTES / 8];
} rfo_observer_flash;

/* The extended observer's gain tables for one parameter set, computed on the host
 * (cargo run -p rfo-ecu --example tables, which writes them as a C constant) and kept
 * in flash; params_hash is the parameters' fingerprint, checked by rfo_init_tables. */
typedef struct rfo_tables {
    uint64_t magic;
    uint64_t params_hash;
    double words[RFO_TABLE_WORDS];
} rfo_tables;

/* An f32 observer's storage, owned by the caller. */
typedef struct rfo_observer_f32 {
    uint64_t words[RFO_OBSERVER_F32_BYTES / 8];
} rfo_observer_f32;

/* The same tables rounded to float (the tables tool with --f32), for rfo_init_tables_f32. */
typedef struct rfo_tables_f32 {
    uint64_t magic;
    uint64_t params_hash;
    float words[RFO_TABLE_WORDS];
} rfo_tables_f32;

int32_t rfo_params_nominal(rfo_params *out);
uint32_t rfo_observer_size(void);
int32_t rfo_init(rfo_observer *storage, const rfo_params *params, char *message, size_t message_len);
int32_t rfo_step(rfo_observer *storage, const rfo_inputs *inputs, rfo_outputs *outputs);

/* The same with the gain tables in flash: a few kB of RAM per observer, no design code. */
uint32_t rfo_observer_flash_size(void);
int32_t rfo_init_tables(rfo_observer_flash *storage, const rfo_params *params, const rfo_tables *tables,
                        char *message, size_t message_len);
int32_t rfo_step_tables(rfo_observer_flash *storage, const rfo_inputs *inputs, rfo_outputs *outputs);

/* The step in f32 (a single-precision FPU), on the f64 design rounded: tables in flash. */
uint32_t rfo_observer_f32_size(void);
/* The paper's observer (observer_model 1, no tables) in f32, designed on the target. */
int32_t rfo_init_f32(rfo_observer_f32 *storage, const rfo_params *params, char *message, size_t message_len);
int32_t rfo_init_tables_f32(rfo_observer_f32 *storage, const rfo_params *params, const rfo_tables_f32 *tables,
                            char *message, size_t message_len);
int32_t rfo_step_f32(rfo_observer_f32 *storage, const rfo_inputs_f32 *inputs, rfo_outputs_f32 *outputs);

/* The grip estimate (docs/grip.md): after each rfo_step, on its outputs and inputs. */
typedef struct rfo_grip {
    uint64_t words[RFO_GRIP_BYTES / 8];
} rfo_grip;

int32_t rfo_grip_params_nominal(rfo_grip_params *out);
uint32_t rfo_grip_size(void);
int32_t rfo_grip_init(rfo_grip *storage, const rfo_grip_params *params, double t_s, double i_li0, char *message,
                      size_t message_len);
int32_t rfo_grip_step(rfo_grip *storage, const rfo_outputs *estimate, const rfo_inputs *inputs,
                      rfo_grip_outputs *outputs);

/* The grip estimate in f32 (beside rfo_step_f32): designed in f64 at init and rounded. */
typedef struct rfo_grip_f32 {
    uint64_t words[RFO_GRIP_F32_BYTES / 8];
} rfo_grip_f32;

uint32_t rfo_grip_f32_size(void);
int32_t rfo_grip_init_f32(rfo_grip_f32 *storage, const rfo_grip_params *params, double t_s, double i_li0,
                          char *message, size_t message_len);
int32_t rfo_grip_step_f32(rfo_grip_f32 *storage, const rfo_outputs_f32 *estimate, const rfo_inputs_f32 *inputs,
                          rfo_grip_outputs_f32 *outputs);

#ifdef __cplusplus
}
#endif

#endif /* RFO_H */
