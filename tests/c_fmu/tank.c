/* A tank as an FMI 2.0 FMU in plain C, for inverse simulation of a plant invsim did not build:
 * A h' = q_in - c sqrt(h) (level h [m], inflow q_in [m3/s], outflow through an orifice), whose
 * exact inverse is q_in = A h_ref' + c sqrt(h_ref). Model Exchange (the state h and its
 * derivative) and Co-Simulation (RK4, 10 internal steps per communication step). A level at or
 * below 0 has no real outflow: an error, not a NaN. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

#define GUID "{4f1c2b7e-58a1-4c3e-9d0a-7a1e5c2b9d10}"
enum { VR_H, VR_Q, VR_A, VR_C, VR_DH, VR_QV, NVARS };

typedef struct {
    fmi2Real r[NVARS];
    fmi2Real time;
    int initialised;
    fmi2CallbackFunctions cb;
    char name[64];
} Tank;

static void logmsg(Tank *t, fmi2Status s, const char *msg) {
    if (t->cb.logger) t->cb.logger(t->cb.componentEnvironment, t->name, s, "log", msg);
}

static void defaults(Tank *t) {
    t->r[VR_H] = 1.0; t->r[VR_Q] = 0.5; t->r[VR_A] = 2.0; t->r[VR_C] = 0.5; t->r[VR_DH] = 0.0;
    t->r[VR_QV] = 1e3;
    t->time = 0.0; t->initialised = 0;
}

/* h' at level h; fmi2Error for a level the model does not cover. */
static fmi2Status deriv(Tank *t, fmi2Real h, fmi2Real *dh) {
    if (!(h > 0.0)) {
        char m[128];
        snprintf(m, sizeof m, "level h = %g: the outflow c sqrt(h) needs h > 0", h);
        logmsg(t, fmi2Error, m);
        return fmi2Error;
    }
    /* The valve passes at most q_valve: beyond it the inflow stays put (no authority). */
    fmi2Real q = t->r[VR_Q] < t->r[VR_QV] ? t->r[VR_Q] : t->r[VR_QV];
    *dh = (q - t->r[VR_C] * sqrt(h)) / t->r[VR_A];
    return fmi2OK;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) { (void)c; (void)on; (void)n; (void)cat; return fmi2OK; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log; (void)type;
    if (!name || !guid || strcmp(guid, GUID) != 0) {
        if (cb && cb->logger) cb->logger(cb->componentEnvironment, name ? name : "?", fmi2Error, "log", "wrong GUID");
        return NULL;
    }
    Tank *t = calloc(1, sizeof(Tank));
    if (!t) return NULL;
    if (cb) t->cb = *cb;
    strncpy(t->name, name, sizeof(t->name) - 1);
    defaults(t);
    return t;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real t0, fmi2Boolean sd, fmi2Real t1) {
    (void)td; (void)tol; (void)sd; (void)t1; ((Tank *)c)->time = t0; return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { ((Tank *)c)->initialised = 1; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { defaults(c); return fmi2OK; }
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Tank *t = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NVARS) { logmsg(t, fmi2Error, "bad vr"); return fmi2Error; }
        if (vr[i] == VR_DH && deriv(t, t->r[VR_H], &t->r[VR_DH]) != fmi2OK) return fmi2Error;
        v[i] = t->r[vr[i]];
    }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Tank *t = c;
    for (size_t i = 0; i < n; i++) { if (vr[i] == VR_DH || vr[i] >= NVARS) { logmsg(t, fmi2Error, "bad vr"); return fmi2Error; } t->r[vr[i]] = v[i]; }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
#ifndef TANK_STATELESS
/* FMU state: the variables and the time (a copy; a state given back is overwritten). Left out
 * with -DTANK_STATELESS, as exporters leave out what an FMU does not offer (TankStateless and
 * TankFlagged: no FMU state, no serialisation, no directional derivatives, no input or output
 * derivatives). */
typedef struct { fmi2Real r[NVARS]; fmi2Real time; int initialised; } TankState;
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
    Tank *t = c;
    if (!s) return fmi2Error;
    TankState *k = *s ? (TankState *)*s : malloc(sizeof(TankState));
    if (!k) return fmi2Error;
    memcpy(k->r, t->r, sizeof t->r); k->time = t->time; k->initialised = t->initialised;
    *s = k;
    return fmi2OK;
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    Tank *t = c; const TankState *k = s;
    if (!k) return fmi2Error;
    memcpy(t->r, k->r, sizeof t->r); t->time = k->time; t->initialised = k->initialised;
    return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; if (s) { free(*s); *s = NULL; } return fmi2OK; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)c; (void)s; (void)n; return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)c; (void)b; (void)n; (void)s; return fmi2Error; }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real dz[], fmi2Real du[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dz; (void)du; return fmi2Error;
}

/* Co-Simulation. */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], const fmi2Real v[]) { (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], fmi2Real v[]) { (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
#endif
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t0, fmi2Real h, fmi2Boolean nsp) {
    Tank *t = c; (void)nsp;
    if (!t->initialised || h <= 0) { logmsg(t, fmi2Error, "fmi2DoStep: not initialised or h <= 0"); return fmi2Error; }
    fmi2Real y = t->r[VR_H], k1, k2, k3, k4, dt = h / 10;
    for (int i = 0; i < 10; i++) {
        if (deriv(t, y, &k1) || deriv(t, y + 0.5 * dt * k1, &k2) || deriv(t, y + 0.5 * dt * k2, &k3) || deriv(t, y + dt * k3, &k4)) return fmi2Error;
        y += dt / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
    }
    t->r[VR_H] = y; t->time = t0 + h;
    return fmi2OK;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) { (void)c; (void)k; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) { if (k == fmi2LastSuccessfulTime) { *v = ((Tank *)c)->time; return fmi2OK; } return fmi2Error; }
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) { (void)c; (void)k; (void)v; return fmi2Error; }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) { (void)c; if (k == fmi2Terminated) { *v = fmi2False; return fmi2OK; } return fmi2Error; }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) { (void)c; (void)k; (void)v; return fmi2Error; }

/* Model Exchange. */
fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *e) {
    (void)c;
    e->newDiscreteStatesNeeded = fmi2False; e->terminateSimulation = fmi2False;
    e->nominalsOfContinuousStatesChanged = fmi2False; e->valuesOfContinuousStatesChanged = fmi2False;
    e->nextEventTimeDefined = fmi2False; e->nextEventTime = 0.0;
    return fmi2OK;
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean nsp, fmi2Boolean *e, fmi2Boolean *t) {
    (void)c; (void)nsp; *e = fmi2False; *t = fmi2False; return fmi2OK;
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((Tank *)c)->time = t; return fmi2OK; }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Tank *t = c;
    if (nx != 1) { logmsg(t, fmi2Error, "fmi2SetContinuousStates: nx must be 1"); return fmi2Error; }
    t->r[VR_H] = x[0]; return fmi2OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real d[], size_t nx) {
    Tank *t = c;
    if (nx != 1) { logmsg(t, fmi2Error, "fmi2GetDerivatives: nx must be 1"); return fmi2Error; }
    return deriv(t, t->r[VR_H], &d[0]);
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t ni) { (void)c; (void)z; return ni ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Tank *t = c;
    if (nx != 1) return fmi2Error;
    x[0] = t->r[VR_H]; return fmi2OK;
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    (void)c; for (size_t i = 0; i < nx; i++) x[i] = 1.0; return fmi2OK;
}
