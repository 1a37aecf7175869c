/*
 * A small FMI 2.0 co-simulation host for the win64 test (scripts/test-win64.sh).
 * One source, built twice: with mingw-w64 for Windows (run under wine) and with
 * gcc for Linux, so the two binaries of one FMU run the same calls.
 *
 *   host LIBRARY RESOURCE_URI GUID INPUT_VR REAL_OUTPUT_VRS BOOLEAN_OUTPUT_VRS [TOLERANCE [AMPLITUDE]]
 *
 * LIBRARY is the FMU's binary (railfmu.dll / railfmu.so) in the unpacked FMU,
 * RESOURCE_URI its fmuResourceLocation, INPUT_VR the value reference of
 * track.y0, the output lists comma-separated value references ("-" for none).
 * TOLERANCE (default 0: none) goes to fmi2SetupExperiment, AMPLITUDE (default
 * 0.004 m) is the height of track.y0's bumps.
 *
 * Run: instantiate, initialise at t = 0, then 2000 steps of 1 ms with track.y0
 * changing every step. After step 1000 the FMU state is taken, serialised and
 * freed; after step 2000 the bytes are deserialised, set, and steps 1001..2000
 * run again. The replay must give the same outputs bit for bit (the same binary
 * from the same state), else the host fails. Printed on stdout, one line a step:
 *   S k t out...   (first run, k = 1..2000)
 *   R k t out...   (replay after the restore, k = 1001..2000)
 * with every Real as %.17g and every Boolean as 0 or 1. Exit 0 only when every
 * call returned fmi2OK, every Real is finite and the replay matched.
 */
#ifdef _WIN32
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf: %.17g rounded correctly */
#include <windows.h>
#include <shellapi.h>
#else
#include <dlfcn.h>
#endif
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status; /* fmi2OK = 0 */
typedef char fmi2Byte;

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

#define STEPS 2000
#define SAVE_AT 1000
#define STEP_SIZE 0.001

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", name ? name : "?", status, category ? category : "?");
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static void *allocate(size_t n, size_t size) { return calloc(n, size); }

static void die(const char *what) {
    fprintf(stderr, "host: %s\n", what);
    exit(2);
}

static void check(fmi2Status s, const char *call, int k) {
    if (s != 0) {
        fprintf(stderr, "host: %s returned status %d (step %d)\n", call, s, k);
        exit(2);
    }
}

static void *lib;

static void *sym(const char *name) {
#ifdef _WIN32
    void *f = (void *)GetProcAddress((HMODULE)lib, name);
#else
    void *f = dlsym(lib, name);
#endif
    if (!f) {
        fprintf(stderr, "host: the library exports no %s\n", name);
        exit(2);
    }
    return f;
}

/* "1,2,3" or "-" → array; returns the count. */
static size_t parse_vrs(const char *text, fmi2ValueReference **out) {
    size_t n = 0, cap = 16;
    const char *p = text;
    *out = malloc(cap * sizeof **out);
    if (!*out) die("out of memory");
    if (strcmp(text, "-") == 0) return 0;
    while (*p) {
        char *end;
        unsigned long v = strtoul(p, &end, 10);
        if (end == p || (*end && *end != ',')) {
            fprintf(stderr, "host: bad value reference list '%s' (expected 1,2,3 or -)\n", text);
            exit(2);
        }
        if (n == cap) {
            cap *= 2;
            *out = realloc(*out, cap * sizeof **out);
            if (!*out) die("out of memory");
        }
        (*out)[n++] = (fmi2ValueReference)v;
        p = *end ? end + 1 : end;
    }
    return n;
}

/* track.y0 before step k (1-based): a smooth bump of height `amplitude`
 * every 0.4 s, 16 p^2 (1-p)^2 with p the phase; plain arithmetic, the same
 * bits on both platforms (no libm call). */
static double input_at(int k, double amplitude) {
    double p = (double)((k - 1) % 400) / 400.0;
    return amplitude * 16.0 * p * p * (1.0 - p) * (1.0 - p);
}

int main(int argc, char **argv) {
    if (argc < 7 || argc > 9) {
        fprintf(stderr, "usage: host LIBRARY RESOURCE_URI GUID INPUT_VR REAL_OUTPUT_VRS BOOLEAN_OUTPUT_VRS [TOLERANCE [AMPLITUDE]]\n");
        return 2;
    }
#ifdef _WIN32
    {
        /* The library path may hold non-ASCII characters: load it by its
         * UTF-16 name from the wide command line. The standard search order
         * (the host's folder first) finds its system DLLs. */
        int wargc;
        wchar_t **wargv = CommandLineToArgvW(GetCommandLineW(), &wargc);
        if (!wargv || wargc != argc) die("cannot read the wide command line");
        lib = (void *)LoadLibraryW(wargv[1]);
        if (!lib) {
            fprintf(stderr, "host: LoadLibraryW(%ls) failed, error %lu\n", wargv[1], (unsigned long)GetLastError());
            return 2;
        }
    }
#else
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "host: dlopen: %s\n", dlerror());
        return 2;
    }
#endif
    const char *uri = argv[2], *guid = argv[3];
    fmi2ValueReference input = (fmi2ValueReference)strtoul(argv[4], NULL, 10);
    fmi2ValueReference *rvr, *bvr;
    size_t nr = parse_vrs(argv[5], &rvr), nb = parse_vrs(argv[6], &bvr);
    if (nr == 0) die("no Real outputs given");
    double tolerance = argc > 7 ? strtod(argv[7], NULL) : 0.0;
    double amplitude = argc > 8 ? strtod(argv[8], NULL) : 0.004;
    if (!(tolerance >= 0.0) || !isfinite(amplitude)) die("TOLERANCE must be >= 0 and AMPLITUDE finite");

    const char *(*GetVersion)(void) = sym("fmi2GetVersion");
    const char *(*GetTypesPlatform)(void) = sym("fmi2GetTypesPlatform");
    fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmi2Boolean,
                                 fmi2Boolean) = sym("fmi2Instantiate");
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) = sym("fmi2SetupExperiment");
    fmi2Status (*EnterInit)(fmi2Component) = sym("fmi2EnterInitializationMode");
    fmi2Status (*ExitInit)(fmi2Component) = sym("fmi2ExitInitializationMode");
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *) = sym("fmi2SetReal");
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *) = sym("fmi2GetReal");
    fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *) = sym("fmi2GetBoolean");
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) = sym("fmi2DoStep");
    fmi2Status (*GetState)(fmi2Component, fmi2FMUstate *) = sym("fmi2GetFMUstate");
    fmi2Status (*SetState)(fmi2Component, fmi2FMUstate) = sym("fmi2SetFMUstate");
    fmi2Status (*FreeState)(fmi2Component, fmi2FMUstate *) = sym("fmi2FreeFMUstate");
    fmi2Status (*StateSize)(fmi2Component, fmi2FMUstate, size_t *) = sym("fmi2SerializedFMUstateSize");
    fmi2Status (*Serialize)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t) = sym("fmi2SerializeFMUstate");
    fmi2Status (*Deserialize)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *) = sym("fmi2DeSerializeFMUstate");
    fmi2Status (*Terminate)(fmi2Component) = sym("fmi2Terminate");
    void (*FreeInstance)(fmi2Component) = sym("fmi2FreeInstance");

    if (strcmp(GetVersion(), "2.0") != 0) die("fmi2GetVersion is not 2.0");
    if (strcmp(GetTypesPlatform(), "default") != 0) die("fmi2GetTypesPlatform is not default");

    fmi2CallbackFunctions cb = {logger, allocate, free, NULL, NULL};
    fmi2Component c = Instantiate("win64test", 1 /* fmi2CoSimulation */, guid, uri, &cb, 0, 0);
    if (!c) die("fmi2Instantiate returned NULL");
    check(SetupExperiment(c, tolerance > 0.0, tolerance, 0.0, 0, 0.0), "fmi2SetupExperiment", 0);
    check(EnterInit(c), "fmi2EnterInitializationMode", 0);
    check(ExitInit(c), "fmi2ExitInitializationMode", 0);

    size_t width = nr + nb;
    double *first = malloc((size_t)STEPS * width * sizeof *first);
    double *row = malloc(width * sizeof *row);
    fmi2Boolean *flags = malloc((nb ? nb : 1) * sizeof *flags);
    if (!first || !row || !flags) die("out of memory");
    fmi2Byte *bytes = NULL;
    size_t nbytes = 0;

    for (int pass = 0; pass < 2; pass++) {
        int from = pass == 0 ? 1 : SAVE_AT + 1;
        for (int k = from; k <= STEPS; k++) {
            double t = (double)(k - 1) * STEP_SIZE;
            double y0 = input_at(k, amplitude);
            check(SetReal(c, &input, 1, &y0), "fmi2SetReal(track.y0)", k);
            check(DoStep(c, t, STEP_SIZE, 1), "fmi2DoStep", k);
            check(GetReal(c, rvr, nr, row), "fmi2GetReal", k);
            if (nb) check(GetBoolean(c, bvr, nb, flags), "fmi2GetBoolean", k);
            for (size_t i = 0; i < nb; i++) row[nr + i] = flags[i] ? 1.0 : 0.0;
            printf("%c %d %.17g", pass == 0 ? 'S' : 'R', k, t + STEP_SIZE);
            for (size_t i = 0; i < width; i++) {
                if (!isfinite(row[i])) {
                    fprintf(stderr, "host: output %zu (value reference %u) is not finite at step %d\n", i, i < nr ? rvr[i] : bvr[i - nr], k);
                    return 2;
                }
                printf(i < nr ? " %.17g" : " %.0f", row[i]);
            }
            printf("\n");
            double *saved = first + (size_t)(k - 1) * width;
            if (pass == 0) {
                memcpy(saved, row, width * sizeof *row);
            } else if (memcmp(saved, row, width * sizeof *row) != 0) {
                fprintf(stderr, "host: step %d after the state was restored differs from the first run\n", k);
                return 3;
            }
            if (pass == 0 && k == SAVE_AT) {
                fmi2FMUstate s = NULL;
                check(GetState(c, &s), "fmi2GetFMUstate", k);
                check(StateSize(c, s, &nbytes), "fmi2SerializedFMUstateSize", k);
                bytes = malloc(nbytes ? nbytes : 1);
                if (!bytes) die("out of memory");
                check(Serialize(c, s, bytes, nbytes), "fmi2SerializeFMUstate", k);
                /* Only the bytes are kept: the restore must need nothing else. */
                check(FreeState(c, &s), "fmi2FreeFMUstate", k);
            }
        }
        if (pass == 0) {
            fmi2FMUstate s = NULL;
            check(Deserialize(c, bytes, nbytes, &s), "fmi2DeSerializeFMUstate", STEPS);
            check(SetState(c, s), "fmi2SetFMUstate", STEPS);
            check(FreeState(c, &s), "fmi2FreeFMUstate", STEPS);
        }
    }
    check(Terminate(c), "fmi2Terminate", STEPS);
    FreeInstance(c);
    fprintf(stderr, "host: %zu Real and %zu Boolean outputs, %d steps, state of %zu bytes restored, replay identical\n", nr, nb, STEPS, nbytes);
    free(bytes);
    free(first);
    free(row);
    free(flags);
    fflush(stdout);
    return 0;
}
