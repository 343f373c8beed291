/*
 * advgl/atomic_file.h -- write a file completely or not at all.
 *
 * Layer: advgl_io.
 *
 * adv_atomic_file_open creates "<path>.tmp-XXXXXX" in the directory of path (so the final
 * rename cannot cross file systems); write through ->fp; adv_atomic_file_commit flushes,
 * closes and renames it over path; adv_atomic_file_abort removes it. A reader of path sees
 * the old file or the whole new one, never a part.
 *
 * A path that exists and is not a regular file -- a terminal, a pipe, /dev/stdout, /dev/null --
 * is written directly (renaming over it would replace the device with a file; a stream has
 * no "whole or nothing" anyway). A directory is ADV_ERR_IO.
 */
#ifndef ADVGL_ATOMIC_FILE_H
#define ADVGL_ATOMIC_FILE_H

#include <advgl/core.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct adv_atomic_file {
    FILE* fp;        /* open for binary writing after a successful open */
    char* path;      /* final path (owned copy) */
    char* temp_path; /* temporary path (owned); NULL when writing a device or pipe directly */
} adv_atomic_file;

/* ADV_ERR_IO (logged with the path and strerror) when the directory is missing or
 * unwritable. On failure *f is zeroed. */
adv_result adv_atomic_file_open(adv_atomic_file* f, const char* path);

/* Flush and close; when ok is true and nothing failed, rename onto the final path, else
 * remove the temporary. Returns ADV_ERR_IO (logged) if any write, close or rename failed,
 * which includes earlier failed fwrite calls (checked through ferror). Always releases f. */
adv_result adv_atomic_file_commit(adv_atomic_file* f);

/* Close and remove the temporary file; safe on a zeroed or released struct. */
void adv_atomic_file_abort(adv_atomic_file* f);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_ATOMIC_FILE_H */
