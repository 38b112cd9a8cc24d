/* A small FMI 2.0 FMU in plain C, independent of invsim's exporter: a damped oscillator
 * x'' + 2 zeta omega x' + omega^2 x = u. Co-Simulation: integrated by RK4 with 10 internal steps
 * per communication step. Model Exchange: the states (x, v) and their derivatives for the
 * master's integrator. The tests compile it against the FMI 2.0 headers shipped in fmpy and run
 * it through invsim's importer and through fmpy. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

#define GUID "{8c4e810f-3df3-4a00-8276-176fa3c9f000}"
enum { VR_X, VR_V, VR_U, VR_OMEGA, VR_ZETA, VR_DX, VR_DV, NVARS };

typedef struct {
    fmi2Real r[NVARS];
    fmi2Real time;
    int initialised;
    int model_exchange;
    fmi2CallbackFunctions cb;
    char name[64];
} Osc;

static void logmsg(Osc *o, fmi2Status s, const char *msg) {
    if (o->cb.logger) o->cb.logger(o->cb.componentEnvironment, o->name, s, "log", msg);
}

static void deriv(const Osc *o, const fmi2Real y[2], fmi2Real d[2]) {
    fmi2Real w = o->r[VR_OMEGA], z = o->r[VR_ZETA];
    d[0] = y[1];
    d[1] = o->r[VR_U] - 2.0 * z * w * y[1] - w * w * y[0];
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) { (void)c; (void)on; (void)n; (void)cat; return fmi2OK; }

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis; (void)log;
    if (!name || !guid || strcmp(guid, GUID) != 0 || (type != fmi2CoSimulation && type != fmi2ModelExchange)) {
        if (cb && cb->logger) cb->logger(cb->componentEnvironment, name ? name : "?", fmi2Error, "log", "wrong GUID or type");
        return NULL;
    }
    Osc *o = calloc(1, sizeof(Osc));
    if (!o) return NULL;
    if (cb) o->cb = *cb;
    strncpy(o->name, name, sizeof(o->name) - 1);
    o->model_exchange = type == fmi2ModelExchange;
    o->r[VR_X] = 1.0; o->r[VR_V] = 0.0; o->r[VR_U] = 0.0; o->r[VR_OMEGA] = 2.0; o->r[VR_ZETA] = 0.1;
    return o;
}
void fmi2FreeInstance(fmi2Component c) { free(c); }
fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real t0, fmi2Boolean sd, fmi2Real t1) {
    (void)td; (void)tol; (void)sd; (void)t1; ((Osc *)c)->time = t0; return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { ((Osc *)c)->initialised = 1; return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) {
    Osc *o = c; o->r[VR_X] = 1.0; o->r[VR_V] = 0.0; o->r[VR_U] = 0.0; o->r[VR_OMEGA] = 2.0; o->r[VR_ZETA] = 0.1;
    o->time = 0.0; o->initialised = 0; return fmi2OK;
}
fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    Osc *o = c;
    fmi2Real y[2] = {o->r[VR_X], o->r[VR_V]}, d[2];
    deriv(o, y, d);
    o->r[VR_DX] = d[0]; o->r[VR_DV] = d[1];
    for (size_t i = 0; i < n; i++) { if (vr[i] >= NVARS) { logmsg(o, fmi2Error, "bad vr"); return fmi2Error; } v[i] = o->r[vr[i]]; }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    Osc *o = c;
    for (size_t i = 0; i < n; i++) { if (vr[i] >= NVARS) { logmsg(o, fmi2Error, "bad vr"); return fmi2Error; } o->r[vr[i]] = v[i]; }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) { (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK; }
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
    Osc *o = c; (void)nsp;
    if (!o->initialised || h <= 0) { logmsg(o, fmi2Error, "fmi2DoStep: not initialised or h <= 0"); return fmi2Error; }
    fmi2Real y[2] = {o->r[VR_X], o->r[VR_V]}, k1[2], k2[2], k3[2], k4[2], tmp[2];
    const int n = 10;
    fmi2Real dt = h / n;
    for (int i = 0; i < n; i++) {
        deriv(o, y, k1);
        for (int j = 0; j < 2; j++) tmp[j] = y[j] + 0.5 * dt * k1[j];
        deriv(o, tmp, k2);
        for (int j = 0; j < 2; j++) tmp[j] = y[j] + 0.5 * dt * k2[j];
        deriv(o, tmp, k3);
        for (int j = 0; j < 2; j++) tmp[j] = y[j] + dt * k3[j];
        deriv(o, tmp, k4);
        for (int j = 0; j < 2; j++) y[j] += dt / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
    }
    o->r[VR_X] = y[0]; o->r[VR_V] = y[1]; o->time = t + h;
    return fmi2OK;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) { (void)c; (void)k; (void)v; return fmi2Error; }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) { if (k == fmi2LastSuccessfulTime) { *v = ((Osc *)c)->time; return fmi2OK; } return fmi2Error; }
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
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((Osc *)c)->time = t; return fmi2OK; }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    Osc *o = c;
    if (nx != 2) { logmsg(o, fmi2Error, "fmi2SetContinuousStates: nx must be 2"); return fmi2Error; }
    o->r[VR_X] = x[0]; o->r[VR_V] = x[1]; return fmi2OK;
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real d[], size_t nx) {
    Osc *o = c;
    if (nx != 2) { logmsg(o, fmi2Error, "fmi2GetDerivatives: nx must be 2"); return fmi2Error; }
    fmi2Real y[2] = {o->r[VR_X], o->r[VR_V]};
    deriv(o, y, d);
    return fmi2OK;
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t ni) { (void)c; (void)z; return ni ? fmi2Error : fmi2OK; }
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    Osc *o = c;
    if (nx != 2) return fmi2Error;
    x[0] = o->r[VR_X]; x[1] = o->r[VR_V]; return fmi2OK;
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    (void)c; for (size_t i = 0; i < nx; i++) x[i] = 1.0; return fmi2OK;
}
