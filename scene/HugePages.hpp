#pragma once
// Transparent huge pages for the large arrays of a step.
//
// A step reads every listed feature pair, every body and every bond once, and
// past the caches (a disc of 10,000 cells and more) the second body of each
// contact and its vertices and faces sit anywhere in memory, so many of those
// reads also miss the TLB with 4 KiB pages (the likely reason; this VM has no
// counters to show it). Backed by 2 MiB pages the contact law took less time
// at each size measured, most at the largest (docs/performance.md, "Huge
// pages", with the figures). Where the kernel hands out huge pages only on
// request (transparent_hugepage = madvise, Debian's default), glibc's malloc
// asks for them when the tunable glibc.malloc.hugetlb=1 is set, and tunables
// are read once, when a program starts: so a program that wants them
// sets the tunable and starts itself again. It does so from the ELF
// .preinit_array, before any library has initialised (OpenMP would already have
// bound its threads, and the binding would outlive the exec). Where a page
// lives changes no number a run computes. DSEM_HUGE_PAGES=0 turns it off (for
// a debugger, or to compare with the 4 KiB pages of earlier measurements).
#include <unistd.h>

#include <cstddef>
#include <string>

namespace dsem {

// The GLIBC_TUNABLES value that adds glibc.malloc.hugetlb=1 to `existing` (the
// present value, null when unset), or "" when there is nothing to add: the
// tunable is set already, to any value (the user's choice stands). The first
// form writes it into `out` (false: nothing to add, or no room), without the
// C++ heap, for preferHugePages.
bool hugePageTunables(const char* existing, char* out, std::size_t size);
std::string hugePageTunables(const char* existing);

// Starts the program again (execv of /proc/self/exe, the same arguments, the
// same process) with the tunable added, unless: it is set already;
// DSEM_HUGE_PAGES=0; this is the second start (DSEM_HUGE_PAGES_STARTED, so it
// never loops, even where the loader drops tunables, as for a setuid
// program); the program runs under valgrind (which would not follow the exec)
// or through the dynamic loader by name; or the kernel's mode is not madvise
// (never: no huge pages; always: it gives them unasked). Returns when it does
// not start again, or when starting failed. Only C library calls: it runs
// before the C++ runtime is initialised.
void preferHugePages(char** argv);

// The kernel's mode for transparent huge pages ("always", "madvise", "never",
// or "" when it cannot tell), and what this process has: "requested" (madvise
// mode and the tunable set to a value other than 0), "not requested",
// "always" (the kernel's own) or "unavailable".
std::string hugePageMode();
std::string hugePageState();

// How much of this process's memory is in transparent huge pages, bytes
// (AnonHugePages of /proc/self/smaps_rollup); -1 when it cannot tell.
long hugePageBytes();

}  // namespace dsem

// Put once, as `DSEM_HUGE_PAGES_AT_START;`, in the file that defines main():
// starts the program again with huge pages requested, before any library
// initialises (preferHugePages). A sanitizer build does nothing: its
// allocator is not glibc's. (The static_assert only takes the semicolon.)
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define DSEM_HUGE_PAGES_AT_START static_assert(true)
#else
#define DSEM_HUGE_PAGES_AT_START                                                                                  \
  namespace {                                                                                                     \
  /* The C library sets environ after the .preinit_array has run: the loader's envp stands in. */                 \
  void dsemHugePagesAtStart(int, char** argv, char** envp) {                                                      \
    if (!environ) environ = envp;                                                                                 \
    dsem::preferHugePages(argv);                                                                                  \
  }                                                                                                               \
  [[gnu::section(".preinit_array"), gnu::used]] void (*const dsemHugePagesEntry)(int, char**,                     \
                                                                                 char**) = &dsemHugePagesAtStart; \
  }                                                                                                               \
  static_assert(true)
#endif
