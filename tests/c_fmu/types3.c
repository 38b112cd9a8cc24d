/* Types3: an FMI 3.0 Co-Simulation FMU in plain C with one input and one output of every FMI 3
 * variable type, and arrays of fixed and structural-parameter size, for testing an importer's
 * Get/Set of each type: every output is a known function of its input and of `steps`, the
 * number of fmi3DoStep calls so far:
 *   numbers:      T_out = T_in + steps           (Float32/64, Int8..UInt64)
 *   Boolean:      b_out = b_in xor (steps odd)
 *   String:       s_out = s_in "#" steps          (e.g. "abc#2")
 *   Binary:       bin_out[k] = bin_in[k] + steps  (each byte, modulo 256)
 *   Enumeration:  e_out = e_in
 *   arrays:       y[k] = u[k] + steps (k + 1), u and y of size n (a structural parameter, 3);
 *                 B = A (steps + 1), A and B 2 x 3;  w = v + steps, v and w Float32 of size 2.
 * With eventModeUsed, every step ends asking for event mode (eventHandlingNeeded), and `updates`
 * counts the fmi3UpdateDiscreteStates calls: a master's event handling made visible.
 * Strict as FMUs from modelling tools are: it refuses to instantiate without a logMessage
 * callback or with another instantiation token, and refuses, with a message naming the value
 * reference, a Get or Set of a variable of another type, a Set of an output, a value count
 * (nValues) that is not the sum of the variables' sizes, and a structural parameter changed
 * from 3. Compiled against the FMI 3.0 headers in tests/c_fmu/fmi3 (BSD, Modelica Association);
 * the functions this FMU does not use return fmi3Error. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3Functions.h"

#define TOKEN "{5b0f3c2e-7d41-4e8a-a6c9-3e2d1f0b7a64}"
#define N 3
#define MAXBIN 64

typedef struct {
    fmi3Float64 f64;
    fmi3Float32 f32;
    fmi3Int8 i8;
    fmi3UInt8 u8;
    fmi3Int16 i16;
    fmi3UInt16 u16;
    fmi3Int32 i32;
    fmi3UInt32 u32;
    fmi3Int64 i64;
    fmi3UInt64 u64;
    fmi3Boolean b;
    char s[256];
    char s_out[300];
    fmi3Byte bin[MAXBIN];
    fmi3Byte bin_out[MAXBIN];
    size_t bin_len;
    fmi3Int64 e;
    fmi3Int32 steps;
    fmi3Int32 updates;
    fmi3Boolean event_mode_used;
    fmi3Float64 time;
    fmi3UInt64 n;
    fmi3Float64 u[N], y[N];
    fmi3Float64 A[6], B[6];
    fmi3Float32 v[2], w[2];
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
} Inst;

static fmi3Status fail(Inst *m, const char *function, const char *what, unsigned vr) {
    char text[300];
    snprintf(text, sizeof text, "%s: value reference %u %s", function, vr, what);
    m->log(m->env, fmi3Error, "logStatusError", text);
    return fmi3Error;
}

static fmi3Status count_error(Inst *m, const char *function, size_t given, size_t needed) {
    char text[300];
    snprintf(text, sizeof text, "%s: nValues = %zu, expected %zu (the sizes of the variables asked for)",
             function, given, needed);
    m->log(m->env, fmi3Error, "logStatusError", text);
    return fmi3Error;
}

/* The outputs from the inputs and the step count. */
static void update(Inst *m) {
    for (int k = 0; k < N; k++) m->y[k] = m->u[k] + m->steps * (k + 1.0);
    for (int k = 0; k < 6; k++) m->B[k] = m->A[k] * (m->steps + 1.0);
    for (int k = 0; k < 2; k++) m->w[k] = m->v[k] + (fmi3Float32)m->steps;
    snprintf(m->s_out, sizeof m->s_out, "%s#%d", m->s, m->steps);
    for (size_t k = 0; k < m->bin_len; k++) m->bin_out[k] = (fmi3Byte)(m->bin[k] + m->steps);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources,
                                         fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference required[], size_t nRequired,
                                         fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
                                         fmi3IntermediateUpdateCallback intermediate) {
    (void)name; (void)resources; (void)visible; (void)loggingOn;
    (void)earlyReturnAllowed; (void)required; (void)nRequired; (void)intermediate;
    if (!log) return NULL;
    if (!token || strcmp(token, TOKEN) != 0) {
        log(env, fmi3Error, "logStatusError", "fmi3InstantiateCoSimulation: wrong instantiation token");
        return NULL;
    }
    Inst *m = calloc(1, sizeof(Inst));
    if (!m) return NULL;
    m->env = env;
    m->log = log;
    m->event_mode_used = eventModeUsed;
    m->f64 = 0.5;
    m->f32 = 0.25f;
    m->i8 = -3;
    m->u8 = 200;
    m->i16 = -300;
    m->u16 = 60000;
    m->i32 = -70000;
    m->u32 = 4000000000u;
    m->i64 = -5000000000ll;
    m->u64 = 9000000000ull;
    m->b = fmi3False;
    strcpy(m->s, "abc");
    m->bin[0] = 0x0a; m->bin[1] = 0xff; m->bin_len = 2;
    m->e = 2;
    m->n = N;
    for (int k = 0; k < N; k++) m->u[k] = k + 1.0;
    for (int k = 0; k < 6; k++) m->A[k] = k + 1.0;
    m->v[0] = 0.5f; m->v[1] = 0.25f;
    update(m);
    return m;
}

void fmi3FreeInstance(fmi3Instance i) { free(i); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean tolDefined, fmi3Float64 tol,
                                       fmi3Float64 start, fmi3Boolean stopDefined, fmi3Float64 stop) {
    (void)tolDefined; (void)tol; (void)stopDefined; (void)stop;
    ((Inst *)i)->time = start;
    return fmi3OK;
}
fmi3Status fmi3ExitInitializationMode(fmi3Instance i) { update(i); return fmi3OK; }
fmi3Status fmi3Terminate(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3Reset(fmi3Instance i) { (void)i; return fmi3Error; }

fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSetState,
                      fmi3Boolean *eventNeeded, fmi3Boolean *terminate, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastTime) {
    Inst *m = i;
    (void)noSetState;
    m->steps++;
    m->time = t + h;
    update(m);
    *eventNeeded = m->event_mode_used;
    *terminate = fmi3False;
    *earlyReturn = fmi3False;
    *lastTime = t + h;
    return fmi3OK;
}

/* A numeric type's scalar input (value reference VR) and output (VR + 1), and one more output
 * (value reference OTHER, value OTHER_VALUE) if OTHER is not 0. */
#define SCALAR(Type, ctype, field, VR, OTHER, OTHER_VALUE)                                      \
    fmi3Status fmi3Get##Type(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,          \
                             ctype values[], size_t nValues) {                                   \
        Inst *m = i;                                                                             \
        if (nvr != nValues) return count_error(m, "fmi3Get" #Type, nValues, nvr);               \
        for (size_t j = 0; j < nvr; j++) {                                                       \
            if (vr[j] == VR) values[j] = m->field;                                               \
            else if (vr[j] == VR + 1) values[j] = (ctype)(m->field + m->steps);                 \
            else if (OTHER && vr[j] == OTHER) values[j] = (ctype)(OTHER_VALUE);                   \
            else return fail(m, "fmi3Get" #Type, "is not a " #Type " variable", vr[j]);        \
        }                                                                                        \
        return fmi3OK;                                                                           \
    }                                                                                            \
    fmi3Status fmi3Set##Type(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,          \
                             const ctype values[], size_t nValues) {                             \
        Inst *m = i;                                                                             \
        if (nvr != nValues) return count_error(m, "fmi3Set" #Type, nValues, nvr);               \
        for (size_t j = 0; j < nvr; j++) {                                                       \
            if (vr[j] == VR) m->field = values[j];                                               \
            else if (vr[j] == VR + 1 || (OTHER && vr[j] == OTHER))                               \
                return fail(m, "fmi3Set" #Type, "is an output", vr[j]);                        \
            else return fail(m, "fmi3Set" #Type, "is not a " #Type " variable", vr[j]);        \
        }                                                                                        \
        return fmi3OK;                                                                           \
    }

SCALAR(Int8, fmi3Int8, i8, 5, 0, 0)
SCALAR(UInt8, fmi3UInt8, u8, 7, 0, 0)
SCALAR(Int16, fmi3Int16, i16, 9, 0, 0)
SCALAR(UInt16, fmi3UInt16, u16, 11, 0, 0)
/* Int32: i32_in 13, i32_out 14, steps 29 and updates 37 (outputs). */
fmi3Status fmi3GetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Int32 values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3GetInt32", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 13: values[j] = m->i32; break;
        case 14: values[j] = m->i32 + m->steps; break;
        case 29: values[j] = m->steps; break;
        case 37: values[j] = m->updates; break;
        default: return fail(m, "fmi3GetInt32", "is not an Int32 variable", vr[j]);
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Int32 values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3SetInt32", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 13: m->i32 = values[j]; break;
        case 14: case 29: case 37: return fail(m, "fmi3SetInt32", "is an output", vr[j]);
        default: return fail(m, "fmi3SetInt32", "is not an Int32 variable", vr[j]);
        }
    }
    return fmi3OK;
}

/* Event mode: entered, the discrete states updated (counted), left for step mode. */
fmi3Status fmi3EnterEventMode(fmi3Instance i) {
    Inst *m = i;
    if (!m->event_mode_used) return fail(m, "fmi3EnterEventMode", "(instance) was made without eventModeUsed", 0);
    return fmi3OK;
}
fmi3Status fmi3EnterStepMode(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance i, fmi3Boolean *needed, fmi3Boolean *terminate,
                                    fmi3Boolean *nominals, fmi3Boolean *values,
                                    fmi3Boolean *defined, fmi3Float64 *next) {
    Inst *m = i;
    m->updates++;
    *needed = fmi3False;
    *terminate = fmi3False;
    *nominals = fmi3False;
    *values = fmi3False;
    *defined = fmi3False;
    *next = 0.0;
    return fmi3OK;
}
SCALAR(UInt32, fmi3UInt32, u32, 15, 0, 0)

/* The Float64 variables: time 0, f64_in 1, f64_out 2, u 31 [n], y 32 [n], A 33 [2,3], B 34 [2,3]. */
static fmi3Float64 *float64_of(Inst *m, fmi3ValueReference vr, size_t *len, int *input) {
    *input = 1;
    switch (vr) {
    case 1: *len = 1; return &m->f64;
    case 31: *len = N; return m->u;
    case 33: *len = 6; return m->A;
    }
    *input = 0;
    switch (vr) {
    case 0: *len = 1; return &m->time;
    case 32: *len = N; return m->y;
    case 34: *len = 6; return m->B;
    }
    return NULL;
}

static size_t values_needed(Inst *m, const fmi3ValueReference vr[], size_t nvr) {
    size_t total = 0, len;
    int input;
    for (size_t j = 0; j < nvr; j++)
        total += (vr[j] == 2 || !float64_of(m, vr[j], &len, &input)) ? 1 : len;
    return total;
}

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t nValues) {
    Inst *m = i;
    size_t needed = values_needed(m, vr, nvr), k = 0, len;
    int input;
    if (needed != nValues) return count_error(m, "fmi3GetFloat64", nValues, needed);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 2) {
            values[k++] = m->f64 + m->steps;
            continue;
        }
        fmi3Float64 *p = float64_of(m, vr[j], &len, &input);
        if (!p) return fail(m, "fmi3GetFloat64", "is not a Float64 variable", vr[j]);
        memcpy(values + k, p, len * sizeof *p);
        k += len;
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues) {
    Inst *m = i;
    size_t needed = values_needed(m, vr, nvr), k = 0, len;
    int input;
    if (needed != nValues) return count_error(m, "fmi3SetFloat64", nValues, needed);
    for (size_t j = 0; j < nvr; j++) {
        fmi3Float64 *p = vr[j] == 2 ? NULL : float64_of(m, vr[j], &len, &input);
        if (vr[j] == 2 || (p && !input)) return fail(m, "fmi3SetFloat64", "is an output", vr[j]);
        if (!p) return fail(m, "fmi3SetFloat64", "is not a Float64 variable", vr[j]);
        memcpy(p, values + k, len * sizeof *p);
        k += len;
    }
    update(m);
    return fmi3OK;
}

/* The Float32 variables: f32_in 3, f32_out 4, v 35 [2], w 36 [2]. */
fmi3Status fmi3GetFloat32(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float32 values[], size_t nValues) {
    Inst *m = i;
    size_t needed = 0, k = 0;
    for (size_t j = 0; j < nvr; j++) needed += (vr[j] == 35 || vr[j] == 36) ? 2 : 1;
    if (needed != nValues) return count_error(m, "fmi3GetFloat32", nValues, needed);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 3: values[k++] = m->f32; break;
        case 4: values[k++] = m->f32 + (fmi3Float32)m->steps; break;
        case 35: values[k++] = m->v[0]; values[k++] = m->v[1]; break;
        case 36: values[k++] = m->w[0]; values[k++] = m->w[1]; break;
        default: return fail(m, "fmi3GetFloat32", "is not a Float32 variable", vr[j]);
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat32(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float32 values[], size_t nValues) {
    Inst *m = i;
    size_t needed = 0, k = 0;
    for (size_t j = 0; j < nvr; j++) needed += (vr[j] == 35 || vr[j] == 36) ? 2 : 1;
    if (needed != nValues) return count_error(m, "fmi3SetFloat32", nValues, needed);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 3: m->f32 = values[k++]; break;
        case 35: m->v[0] = values[k++]; m->v[1] = values[k++]; break;
        case 4: case 36: return fail(m, "fmi3SetFloat32", "is an output", vr[j]);
        default: return fail(m, "fmi3SetFloat32", "is not a Float32 variable", vr[j]);
        }
    }
    update(m);
    return fmi3OK;
}

/* Int64: i64_in 17, i64_out 18, and the Enumeration e_in 27, e_out 28. */
fmi3Status fmi3GetInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Int64 values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3GetInt64", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 17: values[j] = m->i64; break;
        case 18: values[j] = m->i64 + m->steps; break;
        case 27: case 28: values[j] = m->e; break;
        default: return fail(m, "fmi3GetInt64", "is not an Int64 or Enumeration variable", vr[j]);
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Int64 values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3SetInt64", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 17: m->i64 = values[j]; break;
        case 27:
            if (values[j] < 1 || values[j] > 3)
                return fail(m, "fmi3SetInt64", "is an Enumeration of items 1 to 3", vr[j]);
            m->e = values[j];
            break;
        case 18: case 28: return fail(m, "fmi3SetInt64", "is an output", vr[j]);
        default: return fail(m, "fmi3SetInt64", "is not an Int64 or Enumeration variable", vr[j]);
        }
    }
    return fmi3OK;
}

/* UInt64: u64_in 19, u64_out 20, and the structural parameter n 30. */
fmi3Status fmi3GetUInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                         fmi3UInt64 values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3GetUInt64", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 19: values[j] = m->u64; break;
        case 20: values[j] = m->u64 + (fmi3UInt64)m->steps; break;
        case 30: values[j] = m->n; break;
        default: return fail(m, "fmi3GetUInt64", "is not a UInt64 variable", vr[j]);
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetUInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                         const fmi3UInt64 values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3SetUInt64", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        switch (vr[j]) {
        case 19: m->u64 = values[j]; break;
        case 30:
            if (values[j] != N) return fail(m, "fmi3SetUInt64", "(n, structural) is fixed at 3", vr[j]);
            break;
        case 20: return fail(m, "fmi3SetUInt64", "is an output", vr[j]);
        default: return fail(m, "fmi3SetUInt64", "is not a UInt64 variable", vr[j]);
        }
    }
    return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Boolean values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3GetBoolean", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 21) values[j] = m->b;
        else if (vr[j] == 22) values[j] = m->b != (m->steps % 2 == 1);
        else return fail(m, "fmi3GetBoolean", "is not a Boolean variable", vr[j]);
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3SetBoolean", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 21) m->b = values[j];
        else if (vr[j] == 22) return fail(m, "fmi3SetBoolean", "is an output", vr[j]);
        else return fail(m, "fmi3SetBoolean", "is not a Boolean variable", vr[j]);
    }
    return fmi3OK;
}

fmi3Status fmi3GetString(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                         fmi3String values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3GetString", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 23) values[j] = m->s;
        else if (vr[j] == 24) values[j] = m->s_out;
        else return fail(m, "fmi3GetString", "is not a String variable", vr[j]);
    }
    return fmi3OK;
}

fmi3Status fmi3SetString(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                         const fmi3String values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3SetString", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 23) {
            if (!values[j] || strlen(values[j]) >= sizeof m->s)
                return fail(m, "fmi3SetString", "takes a string of at most 255 bytes", vr[j]);
            strcpy(m->s, values[j]);
        } else if (vr[j] == 24) return fail(m, "fmi3SetString", "is an output", vr[j]);
        else return fail(m, "fmi3SetString", "is not a String variable", vr[j]);
    }
    update(m);
    return fmi3OK;
}

fmi3Status fmi3GetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                         size_t sizes[], fmi3Binary values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3GetBinary", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 25) values[j] = m->bin;
        else if (vr[j] == 26) values[j] = m->bin_out;
        else return fail(m, "fmi3GetBinary", "is not a Binary variable", vr[j]);
        sizes[j] = m->bin_len;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr,
                         const size_t sizes[], const fmi3Binary values[], size_t nValues) {
    Inst *m = i;
    if (nvr != nValues) return count_error(m, "fmi3SetBinary", nValues, nvr);
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] == 25) {
            if (sizes[j] > MAXBIN) return fail(m, "fmi3SetBinary", "takes at most 64 bytes", vr[j]);
            memcpy(m->bin, values[j], sizes[j]);
            m->bin_len = sizes[j];
        } else if (vr[j] == 26) return fail(m, "fmi3SetBinary", "is an output", vr[j]);
        else return fail(m, "fmi3SetBinary", "is not a Binary variable", vr[j]);
    }
    update(m);
    return fmi3OK;
}

/* Functions this FMU does not use. */
#pragma GCC diagnostic ignored "-Wunused-parameter"
const char *fmi3GetVersion(void) { return "3.0"; }
fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String c[]) {
    (void)i; (void)on; (void)n; (void)c;
    return fmi3OK;
}
#define UNUSED(name, ...)                                                                        \
    fmi3Status name(fmi3Instance i, __VA_ARGS__) {                                               \
        Inst *m = i;                                                                             \
        m->log(m->env, fmi3Error, "logStatusError", #name ": not provided by this FMU");         \
        return fmi3Error;                                                                        \
    }
fmi3Instance fmi3InstantiateModelExchange(fmi3String a, fmi3String b, fmi3String c, fmi3Boolean d,
                                          fmi3Boolean e, fmi3InstanceEnvironment f,
                                          fmi3LogMessageCallback g) {
    (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g;
    return NULL;
}
fmi3Instance fmi3InstantiateScheduledExecution(fmi3String a, fmi3String b, fmi3String c,
                                               fmi3Boolean d, fmi3Boolean e,
                                               fmi3InstanceEnvironment f, fmi3LogMessageCallback g,
                                               fmi3ClockUpdateCallback h,
                                               fmi3LockPreemptionCallback k,
                                               fmi3UnlockPreemptionCallback l) {
    (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g; (void)h; (void)k; (void)l;
    return NULL;
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance i) { (void)i; return fmi3Error; }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance i) { (void)i; return fmi3Error; }
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) { (void)i; return fmi3Error; }
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance i) { (void)i; return fmi3Error; }
UNUSED(fmi3GetClock, const fmi3ValueReference v[], size_t n, fmi3Clock c[])
UNUSED(fmi3SetClock, const fmi3ValueReference v[], size_t n, const fmi3Clock c[])
UNUSED(fmi3GetNumberOfVariableDependencies, fmi3ValueReference v, size_t *n)
UNUSED(fmi3GetVariableDependencies, fmi3ValueReference v, size_t a[], fmi3ValueReference b[],
       size_t c[], fmi3DependencyKind d[], size_t n)
UNUSED(fmi3GetFMUState, fmi3FMUState *s)
UNUSED(fmi3SetFMUState, fmi3FMUState s)
UNUSED(fmi3FreeFMUState, fmi3FMUState *s)
UNUSED(fmi3SerializedFMUStateSize, fmi3FMUState s, size_t *n)
UNUSED(fmi3SerializeFMUState, fmi3FMUState s, fmi3Byte b[], size_t n)
UNUSED(fmi3DeserializeFMUState, const fmi3Byte b[], size_t n, fmi3FMUState *s)
UNUSED(fmi3GetDirectionalDerivative, const fmi3ValueReference a[], size_t b,
       const fmi3ValueReference c[], size_t d, const fmi3Float64 e[], size_t f, fmi3Float64 g[],
       size_t h)
UNUSED(fmi3GetAdjointDerivative, const fmi3ValueReference a[], size_t b,
       const fmi3ValueReference c[], size_t d, const fmi3Float64 e[], size_t f, fmi3Float64 g[],
       size_t h)
UNUSED(fmi3GetIntervalDecimal, const fmi3ValueReference v[], size_t n, fmi3Float64 a[],
       fmi3IntervalQualifier q[])
UNUSED(fmi3GetIntervalFraction, const fmi3ValueReference v[], size_t n, fmi3UInt64 a[],
       fmi3UInt64 b[], fmi3IntervalQualifier q[])
UNUSED(fmi3GetShiftDecimal, const fmi3ValueReference v[], size_t n, fmi3Float64 a[])
UNUSED(fmi3GetShiftFraction, const fmi3ValueReference v[], size_t n, fmi3UInt64 a[],
       fmi3UInt64 b[])
UNUSED(fmi3SetIntervalDecimal, const fmi3ValueReference v[], size_t n, const fmi3Float64 a[])
UNUSED(fmi3SetIntervalFraction, const fmi3ValueReference v[], size_t n, const fmi3UInt64 a[],
       const fmi3UInt64 b[])
UNUSED(fmi3SetShiftDecimal, const fmi3ValueReference v[], size_t n, const fmi3Float64 a[])
UNUSED(fmi3SetShiftFraction, const fmi3ValueReference v[], size_t n, const fmi3UInt64 a[],
       const fmi3UInt64 b[])
UNUSED(fmi3CompletedIntegratorStep, fmi3Boolean a, fmi3Boolean *b, fmi3Boolean *c)
UNUSED(fmi3SetTime, fmi3Float64 t)
UNUSED(fmi3SetContinuousStates, const fmi3Float64 x[], size_t n)
UNUSED(fmi3GetContinuousStateDerivatives, fmi3Float64 x[], size_t n)
UNUSED(fmi3GetEventIndicators, fmi3Float64 x[], size_t n)
UNUSED(fmi3GetContinuousStates, fmi3Float64 x[], size_t n)
UNUSED(fmi3GetNominalsOfContinuousStates, fmi3Float64 x[], size_t n)
UNUSED(fmi3GetNumberOfEventIndicators, size_t *n)
UNUSED(fmi3GetNumberOfContinuousStates, size_t *n)
UNUSED(fmi3GetOutputDerivatives, const fmi3ValueReference v[], size_t n, const fmi3Int32 o[],
       fmi3Float64 x[], size_t k)
UNUSED(fmi3ActivateModelPartition, fmi3ValueReference v, fmi3Float64 t)
