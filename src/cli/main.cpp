#include <malloc.h>

#include "cli/commands.hpp"

int main(int argc, char** argv) {
#ifdef __GLIBC__
    // Drawing a picture fills thousands of small paths, and cairo allocates and
    // frees a few hundred kilobytes for each. With glibc's defaults every free
    // hands the top of the heap back to the kernel and the next fill faults it
    // in again: 110,000 page faults and a third of the time of drawing the paper
    // run's pictures. Freed memory stays in the process instead (at most a few
    // tens of MB here). The largest threshold glibc documents for 64-bit
    // systems is 32 MB; the trim threshold only where that took, as setting
    // it also fixes the mmap threshold at its default of 128 KB.
    if (mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1) mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
    return soilbin::soilbin_main(argc, argv);
}
