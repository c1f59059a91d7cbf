// The CLI's allocator. With the CMake option LIDARMESH_JEMALLOC (on by default, off in the
// sanitizer trees, whose runtimes own malloc) the lidarmesh executable is linked with
// jemalloc, which reads this string when it starts (MALLOC_CONF in the environment is applied
// after it, so a user can still change it): one arena for all threads. Its thread caches keep
// the workers from waiting for each other, and the pages a scan frees on one thread serve
// the next scan's allocations on any other, where glibc's per-thread arenas each keep their
// own; jemalloc hands unused pages back to the system after 10 s by itself (core/free_heap's
// malloc_trim is then a no-op). modules/maps/README.md, "Compact maps", for the measurements.

#ifdef LIDARMESH_JEMALLOC
extern "C" {
// The symbol jemalloc looks up (Debian's build has no prefix).
extern const char* const malloc_conf;
const char* const malloc_conf = "narenas:1";
}
#endif
