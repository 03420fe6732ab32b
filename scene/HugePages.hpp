#pragma once
// Transparent huge pages for the large arrays of a step.
//
// A step reads every listed feature pair, every body and every bond once, and
// past the caches (a disc of 10,000 cells and more) the second body of each
// contact and its vertices and faces sit anywhere in memory: with 4 KiB pages
// nearly every such read is also a TLB miss. Backed by 2 MiB pages the contact
// law took 11 % less time at 300,000 cells and 3 % less at 3,000
// (docs/performance.md, "Huge pages"). Where the kernel hands out huge pages
// only on request (transparent_hugepage = madvise, Debian's default), glibc's
// malloc asks for them when the tunable glibc.malloc.hugetlb=1 is set, and
// tunables are read once, when a program starts: so a program that wants them
// sets the tunable and starts itself again. Where a page lives changes no
// number a run computes.
#include <string>

namespace dsem {

// The GLIBC_TUNABLES value that adds glibc.malloc.hugetlb=1 to `existing` (the
// present value, null when unset), or "" when there is nothing to add: the
// tunable is set already, to any value (the user's choice stands).
std::string hugePageTunables(const char* existing);

// Call first in main(), before anything else has run: starts the program again
// (the same process, execv of /proc/self/exe with the same arguments) with the
// tunable added, unless it is set already, DSEM_HUGE_PAGES=0 is set, the
// program runs under valgrind (which would not follow the exec), or the kernel
// gives no huge pages (transparent_hugepage = never). Returns when it does not
// start the program again, or when starting it failed.
void preferHugePages(char** argv);

// Whether this process's malloc was asked for huge pages: GLIBC_TUNABLES sets
// glibc.malloc.hugetlb to a value other than 0.
bool hugePagesRequested();

// How much of this process's memory is in transparent huge pages, bytes
// (AnonHugePages of /proc/self/smaps_rollup); -1 when it cannot tell.
long hugePageBytes();

}  // namespace dsem
