/* A stand-in for Windows' bcryptprimitives.dll, which Wine 8 (Debian 12) lacks: Rust's standard
 * library takes its random numbers from ProcessPrng there (Windows 10 and later ship the DLL).
 * Only the Wine tests put it beside the master; it forwards to advapi32's RtlGenRandom. */
#include <windows.h>
BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);
__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x10000000 ? 0x10000000 : (ULONG)len;
        if (!SystemFunction036(data, n)) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
