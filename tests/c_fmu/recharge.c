/* Recharge: an FMI 2.0 Model Exchange FMU in plain C with a state event, a time event and event
 * iteration, and an analytic solution, for testing an importer's event handling:
 *   x' = -k x + u, x(0) = 1; when x falls to `low` (event indicator x - low) x is set back to 1
 *   and `count` goes up; at t_switch (a time event) k changes from k1 to k2. Every event takes
 *   two rounds of fmi2NewDiscreteStates (the second finds nothing new). y = 2 x is an output that
 *   is not a state. never_settle = 1 makes every event after the start ask for another round for ever;
 *   stop_after = N terminates the simulation at the N-th recharge; fail_at >= 0 makes
 *   fmi2GetDerivatives fail (fmi2Fatal) from that time on.
 * Strict as FMUs from modelling tools are: it refuses to instantiate without a logger and the
 * memory callbacks, allocates its instance through them, logs only with logging on (but always
 * errors), and refuses a rate k1 <= 0 with a message; its messages are formats with arguments. Its own declarations of the FMI 2.0 types
 * (no header needed); only what this FMU uses is meaningful, the rest returns fmi2Error. */
#include <stddef.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;
typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

#define EXPORT __attribute__((visibility("default")))
#define GUID "{0d7c5a6e-2b8f-4e61-9c3a-5f1e7b2d4a90}"
enum { X, DX, Y, U, K1, K2, TSW, LOW, FAIL_AT, NREAL };
enum { COUNT = 9, NEVER, STOP_AFTER, ROUNDS, NVR };

typedef struct {
    fmi2Real r[NREAL];
    fmi2Integer count, never_settle, stop_after, rounds;
    fmi2Real time;
    int switched, round, logging;
    fmi2CallbackFunctions cb;
    char name[64];
} M;

static void say(M *m, fmi2Status s, const char *text) {
    if (m->logging || s >= fmi2Error) m->cb.logger(m->cb.componentEnvironment, m->name, s, s >= fmi2Error ? "logStatusError" : "logEvents", text);
}
static fmi2Real rate(M *m) { return m->switched ? m->r[K2] : m->r[K1]; }
static void defaults(M *m) {
    fmi2Real d[NREAL] = {1.0, 0.0, 2.0, 0.0, 1.0, 2.0, 2.5, 0.3, -1.0};
    memcpy(m->r, d, sizeof d);
    m->count = 0; m->never_settle = 0; m->stop_after = 0; m->rounds = 0;
    m->time = 0.0; m->switched = 0; m->round = 0;
}

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }
EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) { (void)n; (void)cat; ((M *)c)->logging = on; return fmi2OK; }

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                                     const fmi2CallbackFunctions *cb, fmi2Boolean vis, fmi2Boolean log) {
    (void)res; (void)vis;
    if (!cb || !cb->logger) return NULL;
    if (!cb->allocateMemory || !cb->freeMemory) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "Missing callback function: allocateMemory and freeMemory are required.");
        return NULL;
    }
    if (!guid || strcmp(guid, GUID) != 0) {
        /* As many tools do: the reason only with logging on. */
        if (log) cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "fmi2Instantiate: the GUID %s does not match this binary's %s (100%% sure)", guid ? guid : "(NULL)", GUID);
        return NULL;
    }
    if (type != fmi2ModelExchange) {
        cb->logger(cb->componentEnvironment, name, fmi2Error, "logStatusError", "fmi2Instantiate: Recharge offers Model Exchange only");
        return NULL;
    }
    M *m = cb->allocateMemory(1, sizeof(M));
    if (!m) return NULL;
    m->cb = *cb;
    strncpy(m->name, name ? name : "", sizeof(m->name) - 1);
    m->logging = log;
    defaults(m);
    return m;
}
EXPORT void fmi2FreeInstance(fmi2Component c) { if (c) { M *m = c; void (*f)(void *) = m->cb.freeMemory; f(m); } }
EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean td, fmi2Real tol, fmi2Real t0, fmi2Boolean sd, fmi2Real t1) {
    (void)td; (void)tol; (void)sd; (void)t1; ((M *)c)->time = t0; return fmi2OK;
}
EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    M *m = c;
    if (!(m->r[K1] > 0.0) || !(m->r[K2] > 0.0)) {
        /* As modelling tools' FMUs log: a format and its arguments. */
        m->cb.logger(m->cb.componentEnvironment, m->name, fmi2Error, "logStatusError", "k1 = %g, k2 = %g: the rates must be > 0 (%s)", m->r[K1], m->r[K2], m->name);
        return fmi2Error;
    }
    m->round = 0;
    return fmi2OK;
}
EXPORT fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2Reset(fmi2Component c) { defaults(c); return fmi2OK; }

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
    M *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NREAL) { say(m, fmi2Error, "fmi2GetReal: not a Real"); return fmi2Error; }
        if (vr[i] == DX) v[i] = -rate(m) * m->r[X] + m->r[U];
        else if (vr[i] == Y) v[i] = 2.0 * m->r[X];
        else v[i] = m->r[vr[i]];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
    M *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= NREAL || vr[i] == DX || vr[i] == Y) { say(m, fmi2Error, "fmi2SetReal: not settable"); return fmi2Error; }
        m->r[vr[i]] = v[i];
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    M *m = c;
    for (size_t i = 0; i < n; i++) {
        switch (vr[i]) {
        case COUNT: v[i] = m->count; break;
        case NEVER: v[i] = m->never_settle; break;
        case STOP_AFTER: v[i] = m->stop_after; break;
        case ROUNDS: v[i] = m->rounds; break;
        default: say(m, fmi2Error, "fmi2GetInteger: not an Integer"); return fmi2Error;
        }
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    M *m = c;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == NEVER) m->never_settle = v[i];
        else if (vr[i] == STOP_AFTER) m->stop_after = v[i];
        else { say(m, fmi2Error, "fmi2SetInteger: not settable"); return fmi2Error; }
    }
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) { (void)vr; (void)v; return n ? (say(c, fmi2Error, "no Booleans"), fmi2Error) : fmi2OK; }
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) { (void)vr; (void)v; return n ? (say(c, fmi2Error, "no Booleans"), fmi2Error) : fmi2OK; }
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) { (void)vr; (void)v; return n ? (say(c, fmi2Error, "no Strings"), fmi2Error) : fmi2OK; }
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) { (void)vr; (void)v; return n ? (say(c, fmi2Error, "no Strings"), fmi2Error) : fmi2OK; }
/* The FMU state: a copy of the instance, allocated through the master's callbacks. */
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
    M *m = c;
    if (!*s) *s = m->cb.allocateMemory(1, sizeof(M));
    if (!*s) { say(m, fmi2Error, "fmi2GetFMUstate: out of memory"); return fmi2Error; }
    memcpy(*s, m, sizeof(M));
    return fmi2OK;
}
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    M *m = c;
    if (!s) { say(m, fmi2Error, "fmi2SetFMUstate: NULL state"); return fmi2Error; }
    memcpy(m, s, sizeof(M));
    return fmi2OK;
}
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) {
    M *m = c;
    if (s && *s) { m->cb.freeMemory(*s); *s = NULL; }
    return fmi2OK;
}
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)c; (void)s; (void)n; return fmi2Error; }
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu, const fmi2ValueReference z[], size_t nz, const fmi2Real dz[], fmi2Real du[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dz; (void)du; return fmi2Error;
}

/* Model Exchange */
EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) { ((M *)c)->round = 0; return fmi2OK; }
EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *e) {
    M *m = c;
    memset(e, 0, sizeof *e);
    m->round++;
    if (m->round == 1) {
        if (!m->switched && m->time >= m->r[TSW]) { m->switched = 1; say(m, fmi2OK, "time event: k -> k2"); }
        if (m->r[X] <= m->r[LOW]) {
            m->r[X] = 1.0;
            m->count++;
            e->valuesOfContinuousStatesChanged = 1;
            say(m, fmi2OK, "state event: recharged");
        }
        e->newDiscreteStatesNeeded = 1; /* a second round, which finds nothing new */
    } else {
        e->newDiscreteStatesNeeded = m->never_settle != 0 && m->time > 0.0;
    }
    m->rounds = m->round;
    e->terminateSimulation = m->stop_after > 0 && m->count >= m->stop_after;
    e->nextEventTimeDefined = !m->switched;
    e->nextEventTime = m->r[TSW];
    return fmi2OK;
}
EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }
EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean np, fmi2Boolean *ev, fmi2Boolean *term) {
    (void)c; (void)np; *ev = 0; *term = 0; return fmi2OK;
}
EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((M *)c)->time = t; return fmi2OK; }
EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
    M *m = c;
    if (n != 1) { say(m, fmi2Error, "fmi2SetContinuousStates: 1 state"); return fmi2Error; }
    m->r[X] = x[0];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
    M *m = c;
    if (n != 1) { say(m, fmi2Error, "fmi2GetDerivatives: 1 state"); return fmi2Error; }
    if (m->r[FAIL_AT] >= 0.0 && m->time >= m->r[FAIL_AT]) {
        /* A model that breaks down, as a solver inside an FMU does: a fatal status, and a log
         * call with a NULL category and instance name, which a master must survive. */
        m->cb.logger(m->cb.componentEnvironment, NULL, fmi2Fatal, NULL, "the model's internal solver broke down (fail_at reached)");
        return fmi2Fatal;
    }
    dx[0] = -rate(m) * m->r[X] + m->r[U];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
    M *m = c;
    if (n != 1) { say(m, fmi2Error, "fmi2GetEventIndicators: 1 indicator"); return fmi2Error; }
    z[0] = m->r[X] - m->r[LOW];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    M *m = c;
    if (n != 1) { say(m, fmi2Error, "fmi2GetContinuousStates: 1 state"); return fmi2Error; }
    x[0] = m->r[X];
    return fmi2OK;
}
EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) { (void)c; for (size_t i = 0; i < n; i++) x[i] = 1.0; return fmi2OK; }
