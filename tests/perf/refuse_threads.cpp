// A stand-in for pthread_create that always fails with EAGAIN, as on a
// system at its process limit. Loaded with LD_PRELOAD by the test
// "cli: a system that refuses new threads" (Linux only): the renderer and
// the PNG writer must then do all the work on the thread they have.
#include <pthread.h>

#include <cerrno>

extern "C" int pthread_create(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*) { return EAGAIN; }
