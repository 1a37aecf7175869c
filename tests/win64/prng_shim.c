/*
 * Test-only stand-in for Windows' bcryptprimitives.dll, which wine 8 lacks:
 * exports ProcessPrng, which Rust's standard library calls on Windows 10 and
 * later for random bytes (hash map keys), implemented with RtlGenRandom
 * (advapi32's SystemFunction036). scripts/test-win64.sh places it beside the
 * test host only when the wine in use has no bcryptprimitives.dll. It never
 * goes into an FMU: on Windows the system's DLL is found.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
