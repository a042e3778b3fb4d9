/* Canaries for scripts/check_sanitizers.sh: each mode commits one error that the sanitizer run
 * must catch. The script compiles this file with the same sanitizer flags as the library and
 * fails if a canary runs clean or its report is not recognised, so a run that silently lost its
 * sanitizer (a flag dropped from the build, an option that turns reports off, a runtime that is
 * not loaded) cannot pass.
 *
 *   sanitizer_canary heap|leak|ub|race */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile int g_shared;
static void* racer(void* arg)
{
    (void)arg;
    for (int i = 0; i < 100000; ++i) g_shared = g_shared + 1;
    return NULL;
}

int main(int argc, char** argv)
{
    const char* mode = argc > 1 ? argv[1] : "";
    if (strcmp(mode, "heap") == 0) {
        char* volatile p = (char*)malloc(8);
        p[8] = 1; /* one past the end */
        free(p);
    } else if (strcmp(mode, "leak") == 0) {
        void* volatile p = malloc(64);
        p = NULL; /* lost */
        (void)p;
    } else if (strcmp(mode, "ub") == 0) {
        volatile int big = 2147483647;
        printf("%d\n", big + argc); /* signed overflow */
    } else if (strcmp(mode, "race") == 0) {
        pthread_t a, b;
        pthread_create(&a, NULL, racer, NULL);
        pthread_create(&b, NULL, racer, NULL);
        pthread_join(a, NULL);
        pthread_join(b, NULL);
    } else {
        fprintf(stderr, "usage: sanitizer_canary heap|leak|ub|race\n");
        return 2;
    }
    return 0;
}
