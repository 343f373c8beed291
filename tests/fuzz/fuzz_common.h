/* Shared by the libFuzzer targets (one include per target): the libFuzzer entry points'
 * declarations, and an initialiser that formats every log message into a sink that touches
 * it, so a bad format string or a dangling name in a message still shows up under the
 * sanitizers without the fuzzer's output filling with messages. */
#ifndef ADVGL_FUZZ_COMMON_H
#define ADVGL_FUZZ_COMMON_H

#include <advgl/core.h>

#include <stdint.h>
#include <string.h>

int LLVMFuzzerInitialize(int* argc, char*** argv);
int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

static void fuzz_quiet_log(adv_log_level level, const char* msg, void* user)
{
    (void)level;
    (void)user;
    volatile size_t n = strlen(msg);
    (void)n;
}

int LLVMFuzzerInitialize(int* argc, char*** argv)
{
    (void)argc;
    (void)argv;
    adv_log_set_callback(fuzz_quiet_log, NULL);
    adv_log_set_level(ADV_LOG_DEBUG); /* format every message */
    return 0;
}

#endif
