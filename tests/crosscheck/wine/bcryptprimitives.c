/* Test-only stand-in for Windows' bcryptprimitives.dll, which wine 8 lacks and Windows 10+ ships:
 * Rust's standard library takes its random seeds from ProcessPrng there. It sits beside the test
 * host under wine and is never packed into an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length); /* RtlGenRandom, advapi32 */

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
