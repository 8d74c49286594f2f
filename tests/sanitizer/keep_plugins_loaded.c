/* Preloaded into MPI tests of the sanitizer build only (tests/CMakeLists.txt).
 *
 * Open MPI 4.1 loads its components (mca_*.so) with dlopen and unloads them with dlclose at MPI_Finalize,
 * leaving small one-off allocations behind. By the time LeakSanitizer reports at exit, those modules are
 * unmapped, so every frame reads "<unknown module>" and no suppression can name it. Keeping the modules
 * mapped (dlclose does nothing) lets each frame name its library, and lsan.supp suppresses exactly the
 * Open MPI libraries: a leak with a frame in dpmapp's own code is still reported. */
int dlclose(void *handle)
{
    (void)handle;
    return 0;
}
