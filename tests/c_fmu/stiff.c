/* A stiff FMI 2.0 test FMU in plain C, independent of invsim's exporter:
 *     x1' = -a x1 + cos t,   x2' = -b (x2 - x1),   x1(0) = x2(0) = 0,
 * eigenvalues -a and -b (a = 1e-3, b = 1e4: seven orders of magnitude apart). x2 follows x1
 * within 1/b seconds; an explicit solver must step below 2.8/b to stay stable, an implicit one
 * need not. `evaluations` counts the fmi2GetDerivatives calls (the work a Model Exchange
 * solver asked for). Co-Simulation: backward Euler, 1000 substeps per step.
 * For the isolation tests it can also fail on purpose: with fault = 1 it dereferences NULL
 * (a segmentation fault), 2 aborts, 3 hangs, in the first fmi2DoStep or fmi2GetDerivatives at
 * or after fault_time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "fmi2Functions.h"

#define GUID "{5b1f3c2e-7d4a-4e8b-9a61-0c2d3e4f5a6b}"
enum { VR_X1, VR_X2, VR_A, VR_B, VR_DX1, VR_DX2, VR_EVALS, VR_FAULT, VR_FAULT_TIME, NVARS };

typedef struct {
    fmi2Real r[NVARS];
    fmi2Integer evaluations, fault;
    fmi2Real time;
    int initialised;
    fmi2CallbackFunctions cb;
    char name[64];
} Stiff;

static void logmsg(Stiff *s, fmi2Status st, const char *msg) {
    if (s->cb.logger) s->cb.logger(s->cb.componentEnvironment, s->name, st, "log", msg);
}

/* The fault asked for, at or after fault_time. */
static void maybe_fail(Stiff *s, fmi2Real t) {
    if (s->fault == 0 || t < s->r[VR_FAULT_TIME]) return;
    if (s->fault == 1) { volatile int *p = NULL; *p = 1; }
    if (s->fault == 2) abort();
    if (s->fault == 3) for (;;) sleep(1);
}

static void deriv(const Stiff *s, fmi2Real t, const fmi2Real x[2], fmi2Real d[2]) {
    d[0] = -s->r[VR_A] * x[0] + cos(t);
    d[1] = -s->r[VR_B] * (x[1] - x[0]);
}

static void reset(Stiff *s) {
    memset(s->r, 0, sizeof s->r);
    s->r[VR_A] = 1e-3; s->r[VR_B] = 1e4; s->r[VR_FAULT_TIME] = 0.5;
    s->evaluations = 0; s->fault = 0; s->time = 0.0; s->initialised = 0;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) { (void)c; (void)on; (void)n; (void)cat; return fmi2OK; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log; (void)type;
    if (!name || !guid || strcmp(guid, GUID) != 0) return NULL;
    Stiff *s = calloc(1, sizeof(Stiff));
    if (!s) return NULL;
    if (cb) s->cb = *cb;
    strncpy(s->name, name, sizeof(s->name) - 1);
    reset(s);
    return s;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real t0, fmi2Boolean sd, fmi2Real t1) {
    (void)td; (void)tol; (void)sd; (void)t1; ((Stiff *)c)->time = t0; return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { ((Stiff *)c)->initialised = 1; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { reset(c); return fmi2OK; }
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Stiff *s = c;
    fmi2Real d[2];
    deriv(s, s->time, s->r, d);
    s->r[VR_DX1] = d[0]; s->r[VR_DX2] = d[1];
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NVARS || vr[i] == VR_EVALS || vr[i] == VR_FAULT) { logmsg(s, fmi2Error, "bad Real vr"); return fmi2Error; }
        v[i] = s->r[vr[i]];
    }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Stiff *s = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NVARS || vr[i] == VR_EVALS || vr[i] == VR_FAULT) { logmsg(s, fmi2Error, "bad Real vr"); return fmi2Error; }
        s->r[vr[i]] = v[i];
    }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    Stiff *s = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == VR_EVALS) v[i] = s->evaluations;
        else if (vr[i] == VR_FAULT) v[i] = s->fault;
        else { logmsg(s, fmi2Error, "bad Integer vr"); return fmi2Error; }
    }
    return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    Stiff *s = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == VR_FAULT && v[i] >= 0 && v[i] <= 3) s->fault = v[i];
        else { logmsg(s, fmi2Error, "fault: expected 0 (none), 1 (segfault), 2 (abort) or 3 (hang)"); return fmi2Error; }
    }
    return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)c; (void)s; (void)n; return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)c; (void)b; (void)n; (void)s; return fmi2Error; }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real dz[], fmi2Real du[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dz; (void)du; return fmi2Error;
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], const fmi2Real v[]) { (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer o[], fmi2Real v[]) { (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error; }
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean nsp) {
    Stiff *s = c; (void)nsp;
    if (!s->initialised || h <= 0) { logmsg(s, fmi2Error, "fmi2DoStep: not initialised or h <= 0"); return fmi2Error; }
    maybe_fail(s, t);
    /* Backward Euler: (1 + a dt) x1' = x1 + dt cos(t'), (1 + b dt) x2' = x2 + b dt x1'. */
    const int n = 1000;
    fmi2Real dt = h / n, a = s->r[VR_A], b = s->r[VR_B];
    for (int i = 1; i <= n; i++) {
        fmi2Real tn = t + i * dt;
        s->r[VR_X1] = (s->r[VR_X1] + dt * cos(tn)) / (1.0 + a * dt);
        s->r[VR_X2] = (s->r[VR_X2] + b * dt * s->r[VR_X1]) / (1.0 + b * dt);
    }
    s->time = t + h;
    return fmi2OK;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) { (void)c; (void)k; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) { if (k == fmi2LastSuccessfulTime) { *v = ((Stiff *)c)->time; return fmi2OK; } return fmi2Error; }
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
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((Stiff *)c)->time = t; return fmi2OK; }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Stiff *s = c;
    if (nx != 2) { logmsg(s, fmi2Error, "fmi2SetContinuousStates: nx must be 2"); return fmi2Error; }
    s->r[VR_X1] = x[0]; s->r[VR_X2] = x[1]; return fmi2OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real d[], size_t nx) {
    Stiff *s = c;
    if (nx != 2) { logmsg(s, fmi2Error, "fmi2GetDerivatives: nx must be 2"); return fmi2Error; }
    maybe_fail(s, s->time);
    s->evaluations++;
    deriv(s, s->time, s->r, d);
    return fmi2OK;
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t ni) { (void)c; (void)z; return ni ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Stiff *s = c;
    if (nx != 2) return fmi2Error;
    x[0] = s->r[VR_X1]; x[1] = s->r[VR_X2]; return fmi2OK;
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    (void)c; for (size_t i = 0; i < nx; i++) x[i] = 1.0; return fmi2OK;
}
