/* advgl_io: write a file completely or not at all (temporary file + rename). */
#include <advgl/atomic_file.h>

#include <errno.h>
#include <fcntl.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static char* copy_string(const char* s)
{
    size_t n = strlen(s) + 1;
    char* p = malloc(n);
    if (p)
        memcpy(p, s, n);
    return p;
}

/* Six characters of [A-Za-z0-9] from a 64-bit value. */
static void fill_suffix(char* out, uint64_t v)
{
    static const char alphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    for (int i = 0; i < 6; i++) {
        out[i] = alphabet[v % 62];
        v /= 62;
    }
}

/* A value that differs between calls, threads and processes. It need not be
 * unpredictable: O_EXCL makes a collision a retry, never a shared file. */
static uint64_t next_name_seed(void)
{
    static atomic_uint_fast64_t counter;
    struct timespec ts = { 0 };
    clock_gettime(CLOCK_REALTIME, &ts);
    uint64_t v = (uint64_t)atomic_fetch_add(&counter, 1) * 0x9E3779B97F4A7C15ull;
    v ^= (uint64_t)getpid() << 32 ^ (uint64_t)ts.tv_nsec ^ (uint64_t)ts.tv_sec << 20;
    v ^= v >> 29; /* splitmix-style finaliser so the low digits change */
    v *= 0xBF58476D1CE4E5B9ull;
    return v ^ (v >> 32);
}

/* mkstemp would create the file 0600; open(O_EXCL, 0666) lets the umask decide, so the
 * renamed result has the permissions any other new file would have. */
static int create_temp(char* temp_path, size_t len)
{
    for (int attempt = 0; attempt < 100; attempt++) {
        fill_suffix(temp_path + len - 6, next_name_seed());
        int fd = open(temp_path, O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    return -1; /* errno is EEXIST */
}

static void release(adv_atomic_file* f)
{
    free(f->path);
    free(f->temp_path);
    memset(f, 0, sizeof *f);
}

/* An existing path that is not a regular file: a device or pipe is opened as it is (see the
 * header), a directory refused. Returns 1 when handled (result in *r), 0 for a regular or
 * missing file. */
static int open_special(adv_atomic_file* f, const char* path, adv_result* r)
{
    struct stat st;
    if (stat(path, &st) != 0 || S_ISREG(st.st_mode))
        return 0;
    if (S_ISDIR(st.st_mode)) {
        adv_logf(ADV_LOG_ERROR, "%s: is a directory", path);
        *r = ADV_ERR_IO;
        return 1;
    }
    f->path = copy_string(path);
    f->fp = f->path ? fopen(path, "wb") : NULL;
    if (!f->fp) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot open for writing: %s", path,
                 f->path ? strerror(errno) : "out of memory");
        release(f);
        *r = ADV_ERR_IO;
        return 1;
    }
    *r = ADV_OK;
    return 1;
}

adv_result adv_atomic_file_open(adv_atomic_file* f, const char* path)
{
    ADV_ASSERT(f && path);
    memset(f, 0, sizeof *f);
    adv_result special;
    if (open_special(f, path, &special))
        return special;
    static const char suffix[] = ".tmp-XXXXXX";
    size_t len = strlen(path);
    f->path = copy_string(path);
    f->temp_path = malloc(len + sizeof suffix);
    if (!f->path || !f->temp_path) {
        adv_logf(ADV_LOG_ERROR, "%s: out of memory", path);
        release(f);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    memcpy(f->temp_path, path, len);
    memcpy(f->temp_path + len, suffix, sizeof suffix);
    int fd = create_temp(f->temp_path, len + sizeof suffix - 1);
    if (fd < 0) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot create temporary file: %s", path, strerror(errno));
        release(f);
        return ADV_ERR_IO;
    }
    f->fp = fdopen(fd, "wb");
    if (!f->fp) {
        adv_logf(ADV_LOG_ERROR, "%s: cannot open temporary file: %s", path, strerror(errno));
        close(fd);
        unlink(f->temp_path);
        release(f);
        return ADV_ERR_IO;
    }
    return ADV_OK;
}

adv_result adv_atomic_file_commit(adv_atomic_file* f)
{
    ADV_ASSERT(f && f->fp && f->path);
    /* No fsync: a concurrent reader already sees old-or-new; durability across a power cut
     * is not promised and would make every test image cost a disk flush. */
    const char* what = NULL;
    int err = 0;
    if (fflush(f->fp) != 0) {
        what = "write failed";
        err = errno;
    } else if (ferror(f->fp)) {
        what = "write failed"; /* an earlier fwrite; its errno is gone */
    }
    if (fclose(f->fp) != 0 && !what) {
        what = "close failed";
        err = errno;
    }
    f->fp = NULL;
    if (!what && f->temp_path && rename(f->temp_path, f->path) != 0) {
        what = "cannot rename temporary file into place";
        err = errno;
    }
    if (what) {
        adv_logf(ADV_LOG_ERROR, "%s: %s: %s", f->path, what,
                 err ? strerror(err) : "earlier write error");
        if (f->temp_path)
            unlink(f->temp_path);
        release(f);
        return ADV_ERR_IO;
    }
    release(f);
    return ADV_OK;
}

void adv_atomic_file_abort(adv_atomic_file* f)
{
    ADV_ASSERT(f);
    if (f->fp)
        fclose(f->fp);
    if (f->temp_path)
        unlink(f->temp_path);
    release(f);
}
