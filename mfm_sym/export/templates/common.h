/* The FMI-version-independent part of an mfm_sym FMU: the variables of one instance, getting and
 * setting them by value reference, the right-hand side and outputs, the Co-Simulation step
 * (Lie-group RK4 at the internal step), the projection of R onto SO(3) for Model Exchange and the
 * bodies of the FMI functions both versions share (values, continuous states, FMU states), which
 * return STATUS_* (the same numbers as fmi2Status and fmi3Status).
 * Included by fmi2.c and fmi3.c after config.h (the model's equations and variable table). */

enum { STATUS_OK = 0, STATUS_WARNING = 1, STATUS_DISCARD = 2, STATUS_ERROR = 3 };
enum { MODE_INSTANTIATED, MODE_INITIALIZATION, MODE_EVENT, MODE_CONTINUOUS, MODE_STEP, MODE_TERMINATED };
enum { KIND_FIXED = 0, KIND_TUNABLE = 1, KIND_INPUT = 2 };

#define NPA (NP > 0 ? NP : 1)
#define NOUTA (NOUT > 0 ? NOUT : 1)
/* value references */
#define VR_TIME 0u
#define VR_P (VR_TIME + 1u)
#define VR_Y (VR_P + NP)
#define VR_YDOT (VR_Y + NY)
#define VR_OUT (VR_YDOT + NY)
#define VR_STEP (VR_OUT + NOUT)
#define VR_END (VR_STEP + 1u)

typedef void (*Reporter)(void *env, int status, const char *message);

typedef struct {
    double t, p[NPA], y[NY], ydot[NY], out[NOUTA], step;
    int mode, fresh;
    Reporter report;
    void *env;
} Model;

static void model_reset(Model *m, Reporter report, void *env)
{
    memset(m, 0, sizeof *m);
    memcpy(m->p, p_start, sizeof p_start);
    memcpy(m->y, y_start, sizeof y_start);
    m->step = DEFAULT_INTERNAL_STEP;
    m->mode = MODE_INSTANTIATED;
    m->report = report;
    m->env = env;
    /* the rotation mask of model.c's Lie-group RK4, shared by the instances: written once, at the first
       instantiation, so that an instance stepping in another thread never sees it being rewritten */
    static int rotations_marked = 0;
    if (!rotations_marked) {
        mark_rotations();
        rotations_marked = 1;
    }
}

static int model_error(Model *m, const char *text)
{
    if (m->report) m->report(m->env, STATUS_ERROR, text);
    return STATUS_ERROR;
}

static int singular(Model *m, int err)
{
    char text[256];
    snprintf(text, sizeof text, "M* is not positive definite at t = %g (the Cholesky pivot of the speed %s is not "
             "positive): a speed that moves only massless bodies, or parameters that are not physical",
             m->t, err >= 1 && err <= NU ? speed_names[err - 1] : "?");
    return model_error(m, text);
}

/* derivatives and outputs at (t, y, p), computed once per change */
static int model_update(Model *m)
{
    int err, i;
    if (m->fresh) return STATUS_OK;
    for (i = 0; i < NY; ++i)
        if (!isfinite(m->y[i])) return model_error(m, "the state is not finite");
    if ((err = MODEL_RHS(m->t, m->y, m->p, m->ydot)) != 0) return singular(m, err);
    model_outputs(m->t, m->y, m->p, m->out);
    m->fresh = 1;
    return STATUS_OK;
}

static int model_get(Model *m, unsigned int vr, double *value)
{
    if (vr == VR_TIME) *value = m->t;
    else if (vr < VR_Y) *value = m->p[vr - VR_P];
    else if (vr < VR_YDOT) *value = m->y[vr - VR_Y];
    else if (vr < VR_OUT) *value = m->ydot[vr - VR_YDOT];
    else if (vr < VR_STEP) *value = m->out[vr - VR_OUT];
    else if (vr == VR_STEP) *value = m->step;
    else {
        char text[96];
        snprintf(text, sizeof text, "no variable with value reference %u", vr);
        return model_error(m, text);
    }
    return STATUS_OK;
}

static int model_set(Model *m, unsigned int vr, double value)
{
    char text[200];
    const int before = m->mode == MODE_INSTANTIATED || m->mode == MODE_INITIALIZATION;
    if (vr >= VR_P && vr < VR_Y) {
        const unsigned int i = vr - VR_P;
        if (!before && p_kind[i] == KIND_FIXED) {
            snprintf(text, sizeof text, "%s is a fixed parameter: it can be set only before initialization ends",
                     parameter_names[i]);
            return model_error(m, text);
        }
        if (!isfinite(value)) {
            snprintf(text, sizeof text, "%s: %g is not a finite number", parameter_names[i], value);
            return model_error(m, text);
        }
        m->p[i] = value;
    } else if (vr >= VR_Y && vr < VR_YDOT) {
        if (!before) return model_error(m, "states are set by their start values (or fmi2SetContinuousStates)");
        m->y[vr - VR_Y] = value;
    } else if (vr == VR_STEP) {
        if (!before) return model_error(m, "the internal step is fixed after initialization");
        if (!(value > 0.0) || !isfinite(value)) return model_error(m, "the internal step must be a positive number");
        m->step = value;
    } else {
        snprintf(text, sizeof text, "the variable with value reference %u cannot be set", vr);
        return model_error(m, text);
    }
    m->fresh = 0;
    return STATUS_OK;
}

/* Co-Simulation: steps of m->step from t to t + h, the last one shortened to end at t + h
   (the grid of mfm_sym.simulation.integrate_fixed), each a Lie-group RK4 step */
static int model_do_step(Model *m, double t, double h)
{
    const double t_end = t + h, n = (t_end - t) / m->step;
    long k, steps;
    int i, err;
    if (h < 0.0 || !isfinite(h)) return model_error(m, "the communication step must be a non-negative number");
    if (h == 0.0) return STATUS_OK;
    steps = fabs(n - floor(n + 0.5)) <= 1e-9 * (n > 1.0 ? n : 1.0) ? (long)floor(n + 0.5) : (long)ceil(n);
    if (steps < 1) steps = 1;
    for (k = 0; k < steps; ++k) {
        const double tk = t + k * m->step, hk = k < steps - 1 ? m->step : t_end - tk;
        m->t = tk;
        if ((err = lie_rk4(tk, hk, m->y, m->p)) != 0) { m->fresh = 0; return singular(m, err); }
        for (i = 0; i < NY; ++i)
            if (!isfinite(m->y[i])) return model_error(m, "the state became non-finite; try a smaller internal step");
    }
    m->t = t_end;
    m->fresh = 0;
    return model_update(m);
}

/* max |R^T R - I| over the rotation blocks */
static double orthogonality_error(const double *y)
{
    double worst = 0.0;
    int r, i, j, k;
    for (r = 0; r < NROT; ++r) {
        const double *R = y + rot_index[r][0];
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j) {
                double s = i == j ? -1.0 : 0.0;
                for (k = 0; k < 3; ++k) s += R[3 * k + i] * R[3 * k + j];
                if (fabs(s) > worst) worst = fabs(s);
            }
    }
    return worst;
}

static int model_needs_projection(Model *m)
{
    return NROT > 0 && orthogonality_error(m->y) > PROJECTION_TOLERANCE;
}

/* R <- R (3 I - R^T R) / 2 (Newton's iteration for the polar factor) until |R^T R - I| < 1e-15 */
static int model_project(Model *m)
{
    int r, i, j, k, it;
    if (!model_needs_projection(m)) return 0;
    for (it = 0; it < 8 && orthogonality_error(m->y) > 1e-15; ++it)
        for (r = 0; r < NROT; ++r) {
            double *R = m->y + rot_index[r][0], S[9], N[9];
            for (i = 0; i < 3; ++i)
                for (j = 0; j < 3; ++j) {
                    double s = 0.0;
                    for (k = 0; k < 3; ++k) s += R[3 * k + i] * R[3 * k + j];
                    S[3 * i + j] = (i == j ? 3.0 : 0.0) - s;
                }
            for (i = 0; i < 3; ++i)
                for (j = 0; j < 3; ++j) {
                    double s = 0.0;
                    for (k = 0; k < 3; ++k) s += R[3 * i + k] * S[3 * k + j];
                    N[3 * i + j] = 0.5 * s;
                }
            memcpy(R, N, sizeof N);
        }
    m->fresh = 0;
    return 1;
}

#ifdef MODEL_HAS_JACOBIANS
#include "jacobian.h"
#endif

static int model_directional_derivative(Model *m, const unsigned int *unknown, size_t nu, const unsigned int *known,
                                        size_t nk, const double *dv_known, double *dv_unknown)
{
#ifdef MODEL_HAS_JACOBIANS
    return jacobian_product(m, unknown, nu, known, nk, dv_known, dv_unknown);
#else
    (void)unknown; (void)nu; (void)known; (void)nk; (void)dv_known; (void)dv_unknown;
    return model_error(m, "this FMU provides no directional derivatives (providesDirectionalDerivative=false)");
#endif
}

/* ------------------------------------------------------------------ the FMI functions' shared bodies */
/* get and set the variables vr[0..n) (values of the derivatives and outputs computed first) */
static int model_get_values(Model *m, const unsigned int *vr, size_t n, double *values)
{
    size_t i;
    if (n > 0 && model_update(m) >= STATUS_ERROR) return STATUS_ERROR;
    for (i = 0; i < n; ++i)
        if (model_get(m, vr[i], &values[i]) != STATUS_OK) return STATUS_ERROR;
    return STATUS_OK;
}

static int model_set_values(Model *m, const unsigned int *vr, size_t n, const double *values)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (model_set(m, vr[i], values[i]) != STATUS_OK) return STATUS_ERROR;
    return STATUS_OK;
}

/* the getters and setters of the types the FMU has no variables of: fine for none, an error for any */
static int model_no_variables(Model *m, size_t n, const char *type)
{
    char text[96];
    if (n == 0) return STATUS_OK;
    snprintf(text, sizeof text, "this FMU has no %s variables", type);
    return model_error(m, text);
}

/* Model Exchange: the time, the continuous states y, their derivatives and nominals */
static int model_set_time(Model *m, double t)
{
    m->t = t;
    m->fresh = 0;
    return STATUS_OK;
}

static int model_set_states(Model *m, const double *x, size_t nx)
{
    if (nx != NY) return STATUS_ERROR;
    memcpy(m->y, x, sizeof(double) * NY);
    m->fresh = 0;
    return STATUS_OK;
}

static int model_get_states(const Model *m, double *x, size_t nx)
{
    if (nx != NY) return STATUS_ERROR;
    memcpy(x, m->y, sizeof(double) * NY);
    return STATUS_OK;
}

static int model_get_derivatives(Model *m, double *dx, size_t nx)
{
    if (nx != NY) return STATUS_ERROR;
    if (model_update(m) >= STATUS_ERROR) return STATUS_ERROR;
    memcpy(dx, m->ydot, sizeof(double) * NY);
    return STATUS_OK;
}

static int model_get_nominals(double *x, size_t nx)
{
    size_t i;
    if (nx != NY) return STATUS_ERROR;
    for (i = 0; i < nx; ++i) x[i] = 1.0;
    return STATUS_OK;
}

/* FMU states: a copy of the Model (into *state, allocated unless *state is one already) */
static int model_state_get(const Model *m, void **state)
{
    Model *copy = *state ? (Model *)*state : (Model *)malloc(sizeof(Model));
    if (!copy) return STATUS_ERROR;
    *copy = *m;
    *state = copy;
    return STATUS_OK;
}

static int model_state_set(Model *m, const void *state)
{
    Reporter report = m->report;
    void *env = m->env;
    if (!state) return STATUS_ERROR;
    *m = *(const Model *)state;
    m->report = report; /* a state may come from another process: its pointers are this instance's */
    m->env = env;
    return STATUS_OK;
}

static int model_state_free(void **state)
{
    if (state && *state) { free(*state); *state = NULL; }
    return STATUS_OK;
}

static int model_state_serialize(const void *state, void *bytes, size_t size)
{
    if (!state || size < sizeof(Model)) return STATUS_ERROR;
    memcpy(bytes, state, sizeof(Model));
    return STATUS_OK;
}

static int model_state_deserialize(const void *bytes, size_t size, void **state)
{
    Model *copy;
    if (size < sizeof(Model)) return STATUS_ERROR;
    copy = *state ? (Model *)*state : (Model *)malloc(sizeof(Model));
    if (!copy) return STATUS_ERROR;
    memcpy(copy, bytes, sizeof(Model));
    *state = copy;
    return STATUS_OK;
}
