/* Test-only stand-in for Windows' bcryptprimitives.dll, which Debian's Wine 8.0 lacks: Rust's std
 * imports ProcessPrng from it (real Windows 10 and later has it). Forwards to RtlGenRandom
 * (advapi32's SystemFunction036), which Wine has. Placed next to the test driver under Wine only;
 * never shipped in an FMU. */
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
