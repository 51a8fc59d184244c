// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
//
// A census of a process's threads, loaded with LD_PRELOAD by the thread-budget tests:
// it stands in for pthread_create (libgomp's, libstdc++'s and Mesa's threads all start
// there), counts the threads alive at once, the main thread included, and at exit
// appends the largest count to the file named by BDE_THREAD_CENSUS. Sampling
// /proc/PID/task from outside can miss a short phase; this cannot.

#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>

typedef int (*CreateFunction)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);

static atomic_int alive = 1;  // the main thread
static atomic_int peak = 1;

struct Start {
    void* (*routine)(void*);
    void* argument;
};

static void leave(void* unused) {
    (void)unused;
    atomic_fetch_sub(&alive, 1);
}

static void* run(void* start) {
    const struct Start s = *(struct Start*)start;
    free(start);
    void* result = NULL;
    pthread_cleanup_push(leave, NULL);  // pthread_exit and cancellation leave too
    result = s.routine(s.argument);
    pthread_cleanup_pop(1);
    return result;
}

int pthread_create(pthread_t* thread, const pthread_attr_t* attributes, void* (*routine)(void*),
                   void* argument) {
    static CreateFunction create;
    if (!create) create = (CreateFunction)dlsym(RTLD_NEXT, "pthread_create");
    struct Start* start = malloc(sizeof *start);
    if (!start) return EAGAIN;
    start->routine = routine;
    start->argument = argument;
    const int now = atomic_fetch_add(&alive, 1) + 1;
    int seen = atomic_load(&peak);
    while (now > seen && !atomic_compare_exchange_weak(&peak, &seen, now)) {
    }
    const int rc = create(thread, attributes, run, start);
    if (rc != 0) {
        atomic_fetch_sub(&alive, 1);
        free(start);
    }
    return rc;
}

__attribute__((destructor)) static void report(void) {
    const char* path = getenv("BDE_THREAD_CENSUS");
    if (!path) return;
    FILE* out = fopen(path, "a");
    if (!out) return;
    fprintf(out, "%d\n", atomic_load(&peak));
    fclose(out);
}
