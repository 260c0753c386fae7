// jemalloc's options for every binary linked against it (TTR_JEMALLOC): a
// background thread returns freed pages to the system on its decay timer, so
// an idle server's RSS falls back after sessions end instead of staying at its
// peak until the next allocation burst (docs/operations.md, "Memory").
// MALLOC_CONF in the environment is applied after these and can override them.
extern "C" {
// NOLINTNEXTLINE: the name jemalloc reads.
const char* malloc_conf = "background_thread:true,dirty_decay_ms:5000,muzzy_decay_ms:5000";
}
