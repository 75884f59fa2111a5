// Linked into `brittle` and the leak probe in the sanitizer build only (CMakeLists.txt). Open MPI
// loads its components (mca_*.so, and through its pmix component the PMIx library) with dlopen
// and unloads them at MPI_Finalize; LeakSanitizer reports leaks at exit, when those libraries
// are gone, so their frames print as "<unknown module>" and no rule can name them. A dlclose that
// does nothing keeps every library loaded to the end, so each frame of a leak's stack names its
// library and tests/sanitize/openmpi.supp can name the library that made the leak. The process
// exits right after, so nothing is lost by not unloading. The executable exports the symbol
// (-Wl,--export-dynamic-symbol=dlclose), so the libraries' calls reach it instead of libc's.
extern "C" int dlclose(void* /*handle*/) { return 0; }
