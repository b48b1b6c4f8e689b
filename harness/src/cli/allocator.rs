//! The C allocator's settings for the `auv-cosim` process (not for the Python extension, whose
//! process is the interpreter's).
//!
//! A recording passes blocks of rows to its writer threads, and Rerun's encoder fills and frees
//! buffers of a few hundred kilobytes per chunk. With glibc's defaults each such buffer is new
//! memory from the kernel: a block above 128 KiB is its own mapping, and free memory over 128 KiB
//! at the top of a heap goes back to the kernel, so every reuse page-faults and zeroes its pages
//! again. Keeping them (mappings only above 32 MiB, the most glibc allows, and up to 64 MiB of
//! free memory kept, twice that, as glibc's own adjustment would) took a 200 s `dive_pid` with
//! `--rrd --csv` from about 5 500 page faults to 3 400 and 6 % off its wall
//! (docs/performance.md says how it was measured).

/// Set once, first thing in `main`, before any thread allocates.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes two of the allocator's thresholds; called before any other
    // thread exists. A value it refuses leaves the default (it returns 0), which is harmless.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 64 << 20);
    }
}
