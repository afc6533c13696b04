/* Test-only stand-in for Windows' bcryptprimitives.dll, which Wine 8 lacks.
 *
 * Rust's standard library on Windows imports ProcessPrng from bcryptprimitives.dll (present on
 * Windows 10 and later) for its random numbers. The replay host runs under Debian's Wine 8, which
 * has no such DLL, so `make platform-hosts` builds this one beside the host's .exe. It fills the
 * buffer from RtlGenRandom (advapi32's SystemFunction036), which Wine implements. The FMUs ship
 * without it: on Windows the system's own DLL is used. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
