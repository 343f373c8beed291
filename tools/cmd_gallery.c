/* advgl gallery: render every demo headless into DIR/NAME.png and write DIR/index.html.
 * Each demo runs in its own process (this executable's `run`), so one that crashes or fails
 * is reported and the others still render. */
#include "cli.h"

#include <advgl/atomic_file.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

typedef struct job {
    const adv_demo* demo;
    pid_t pid;
    bool ok;
    double frame_ms;
    char why[512]; /* first error line, for the page and the summary */
} job;

typedef struct gallery {
    const char* dir;
    const char* only; /* --demos: comma-separated names, NULL for every demo */
    int width, height, frames, jobs;
    job* items;
    size_t count, finished;
    cli_progress progress; /* on stderr; the per-demo lines go to stdout */
} gallery;

/* A per-demo line on stdout, below the progress bar when both are on one terminal. */
static void report_line(gallery* g, const char* fmt, ...) ADV_PRINTF(2, 3);
static void report_line(gallery* g, const char* fmt, ...)
{
    cli_progress_clear(&g->progress);
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    fflush(stdout);
    cli_progress_set(&g->progress, ++g->finished);
}

/* buf = DIR/NAME.EXT; false if it does not fit (paths longer than 4 KiB). */
static bool path_in(char* buf, size_t size, const gallery* g, const char* name, const char* ext)
{
    int n = snprintf(buf, size, "%s/%s%s", g->dir, name, ext);
    return n >= 0 && (size_t)n < size;
}

static bool spawn_job(const gallery* g, job* j)
{
    char png[4096], out[4096], log[4096], size[64], frames[32], stem[300];
    snprintf(stem, sizeof stem, "logs/%s", j->demo->name);
    if (!path_in(png, sizeof png, g, j->demo->name, ".png") ||
        !path_in(out, sizeof out, g, stem, ".stats") ||
        !path_in(log, sizeof log, g, stem, ".log")) {
        snprintf(j->why, sizeof j->why, "output path too long");
        return false;
    }
    snprintf(size, sizeof size, "%dx%d", g->width, g->height);
    snprintf(frames, sizeof frames, "%d", g->frames);
    unlink(png); /* a stale picture must not pass for this run's */

    const char* self = cli_self_path();
    char* argv[] = { "advgl",  "run", (char*)j->demo->name, "--headless", "--stats", "--out", png,
                     "--size", size,  "--frames",           frames,       NULL };
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = self ? posix_spawn(&j->pid, self, &fa, NULL, argv, environ) : ENOENT;
    posix_spawn_file_actions_destroy(&fa);
    if (e != 0) {
        snprintf(j->why, sizeof j->why, "could not start %s: %s", self ? self : "advgl",
                 strerror(e));
        j->pid = 0;
        return false;
    }
    return true;
}

/* The first line of a file that mentions an error, else its first line. */
static void first_error_line(const char* path, char* buf, size_t size)
{
    FILE* f = fopen(path, "r");
    char line[400], first[400] = "";
    buf[0] = 0;
    while (f && fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = 0;
        if (!first[0])
            snprintf(first, sizeof first, "%s", line);
        if (strstr(line, "error")) {
            snprintf(buf, size, "%s", line);
            break;
        }
    }
    if (!buf[0])
        snprintf(buf, size, "%s", first);
    if (f)
        fclose(f);
}

static void finish_job(gallery* g, job* j, int status)
{
    char path[4096], log[4096], stem[300];
    snprintf(stem, sizeof stem, "logs/%s", j->demo->name);
    path_in(path, sizeof path, g, stem, ".stats");
    path_in(log, sizeof log, g, stem, ".log");
    FILE* f = fopen(path, "r");
    if (!f || fscanf(f, "frame_ms=%lf", &j->frame_ms) != 1)
        j->frame_ms = -1;
    if (f)
        fclose(f);
    j->ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!j->ok) {
        char line[400];
        first_error_line(log, line, sizeof line);
        if (WIFSIGNALED(status))
            snprintf(j->why, sizeof j->why, "killed by signal %d (%s)%s%s", WTERMSIG(status),
                     strsignal(WTERMSIG(status)), line[0] ? ": " : "", line);
        else
            snprintf(j->why, sizeof j->why, "exit %d: %s", WEXITSTATUS(status), line);
    }
    j->pid = 0;
    if (j->ok)
        report_line(g, "ok    %-20s %8.2f ms\n", j->demo->name, j->frame_ms);
    else
        report_line(g, "FAIL  %-20s %s\n", j->demo->name, j->why);
}

/* Run every job, at most g->jobs at a time. */
static void run_all(gallery* g)
{
    size_t next = 0, running = 0;
    while (next < g->count || running > 0) {
        while (running < (size_t)g->jobs && next < g->count) {
            job* j = &g->items[next++];
            if (spawn_job(g, j))
                running++;
            else
                report_line(g, "FAIL  %-20s %s\n", j->demo->name, j->why);
        }
        int status;
        pid_t pid = wait(&status);
        if (pid < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        for (size_t i = 0; i < g->count; i++)
            if (g->items[i].pid == pid) {
                finish_job(g, &g->items[i], status);
                running--;
            }
    }
}

static void html_text(FILE* f, const char* s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '&': fputs("&amp;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
    }
}

static void write_card(FILE* f, const job* j)
{
    const adv_demo* d = j->demo;
    fprintf(f, "<figure%s>\n", j->ok ? "" : " class=\"failed\"");
    if (j->ok) {
        fprintf(f, "<a href=\"%s.png\"><img src=\"%s.png\" alt=\"", d->name, d->name);
        html_text(f, d->summary);
        fputs("\"></a>\n", f);
    } else {
        fputs("<div class=\"error\">failed: ", f);
        html_text(f, j->why);
        fprintf(f, " (<a href=\"logs/%s.log\">log</a>)</div>\n", d->name);
    }
    fputs("<figcaption><b>", f);
    html_text(f, d->name);
    fputs("</b> <span class=\"section\">", f);
    html_text(f, strcmp(d->section, "-") == 0 ? "infrastructure" : d->section);
    fputs("</span> ", f);
    html_text(f, d->title ? d->title : "");
    fputs("<br>", f);
    html_text(f, d->summary);
    if (j->ok && j->frame_ms >= 0)
        fprintf(f, "<br><span class=\"time\">%.2f ms per frame</span>", j->frame_ms);
    fputs("<br><code>advgl run ", f);
    html_text(f, d->name);
    fputs("</code></figcaption>\n</figure>\n", f);
}

static adv_result write_index(const gallery* g)
{
    char path[4096];
    path_in(path, sizeof path, g, "index", ".html");
    adv_atomic_file af;
    adv_result r = adv_atomic_file_open(&af, path);
    if (r != ADV_OK)
        return r;
    FILE* f = af.fp;
    fprintf(
        f,
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<title>advgl gallery</title>\n<style>\n"
        "body{font-family:sans-serif;background:#1b1d22;color:#ddd;margin:2em}\n"
        "main{display:grid;grid-template-columns:repeat(auto-fill,minmax(320px,1fr));gap:1.5em}\n"
        "figure{margin:0;background:#25282f;padding:.6em;border-radius:6px}\n"
        "img{width:100%%;image-rendering:auto;display:block}\n"
        ".failed{outline:2px solid #d33}.error{color:#f77;min-height:6em}\n"
        ".section{color:#9bd}.time{color:#999}a{color:#9bd}code{color:#cc9}\n"
        "</style></head><body>\n<h1>advgl gallery</h1>\n"
        "<p>Every demo of advgl %s rendered headless at %dx%d (%d frames each; the "
        "time is the median per frame).</p>\n<main>\n",
        ADVGL_VERSION_STRING, g->width, g->height, g->frames);
    for (size_t i = 0; i < g->count; i++)
        write_card(f, &g->items[i]);
    fputs("</main>\n</body></html>\n", f);
    return adv_atomic_file_commit(&af);
}

static int mkdir_p(const char* dir)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char* p = buf + 1; *p; p++)
        if (*p == '/') {
            *p = 0;
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return -1;
            *p = '/';
        }
    return mkdir(buf, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

/* g->items: every demo, or the ones --demos names (in the order given, each once). A name
 * that is no demo is a usage error naming it; nothing is written before this check. */
static int select_demos(gallery* g)
{
    size_t n = 0;
    const adv_demo* const* demos = adv_demos(&n);
    g->items = calloc(n ? n : 1, sizeof *g->items);
    if (!g->items)
        return cli_runtime_error(&cmd_gallery, "out of memory");
    g->count = 0;
    if (!g->only) {
        for (size_t i = 0; i < n; i++)
            g->items[g->count++].demo = demos[i];
        return 0;
    }
    for (const char* p = g->only; *p;) {
        size_t len = strcspn(p, ",");
        char name[128];
        const adv_demo* d = NULL;
        if (len > 0 && len < sizeof name) {
            memcpy(name, p, len);
            name[len] = '\0';
            d = adv_demo_find(name);
        }
        if (!d) {
            free(g->items);
            return cli_usage_error(&cmd_gallery, "--demos: '%.*s' is not a demo (advgl list shows them)",
                                   (int)(len < 100 ? len : 100), p);
        }
        bool seen = false;
        for (size_t i = 0; i < g->count; i++)
            seen |= g->items[i].demo == d;
        if (!seen)
            g->items[g->count++].demo = d;
        p += len;
        if (*p == ',' && *++p == '\0') {
            free(g->items);
            return cli_usage_error(&cmd_gallery, "--demos: a name is missing after the last comma");
        }
    }
    if (g->count == 0) {
        free(g->items);
        return cli_usage_error(&cmd_gallery, "--demos: no demo named");
    }
    return 0;
}

static int gallery_main(int argc, char** argv)
{
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    gallery g = {
        .dir = "gallery", .width = 512, .height = 512, .frames = 3, .jobs = cpus > 0 ? (int)cpus : 1
    };
    for (int i = 1; i < argc; i++) {
        int m;
        if ((m = cli_opt_string(&cmd_gallery, argc, argv, &i, "--out", &g.dir)) ||
            (m = cli_opt_size(&cmd_gallery, argc, argv, &i, "--size", &g.width, &g.height)) ||
            (m = cli_opt_int(&cmd_gallery, argc, argv, &i, "--frames", 1, 1000, &g.frames)) ||
            (m = cli_opt_int(&cmd_gallery, argc, argv, &i, "--jobs", 1, 256, &g.jobs)) ||
            (m = cli_opt_string(&cmd_gallery, argc, argv, &i, "--demos", &g.only))) {
            if (m < 0)
                return EXIT_USAGE;
        } else {
            return cli_usage_error(&cmd_gallery, "unknown argument '%s'", argv[i]);
        }
    }
    int m = select_demos(&g);
    if (m != 0)
        return m;
    char logs[4096];
    path_in(logs, sizeof logs, &g, "logs", "");
    if (mkdir_p(g.dir) != 0 || mkdir_p(logs) != 0)
        return cli_runtime_error(&cmd_gallery, "cannot create %s: %s", logs, strerror(errno));

    cli_progress_begin(&g.progress, "gallery", "demos", g.count);
    run_all(&g);
    cli_progress_end(&g.progress);

    int failed = 0;
    for (size_t i = 0; i < g.count; i++)
        failed += !g.items[i].ok;
    adv_result r = write_index(&g);
    if (r != ADV_OK) {
        free(g.items);
        return cli_runtime_error(&cmd_gallery, "could not write %s/index.html", g.dir);
    }
    printf("wrote %s/index.html: %zu demos, %d failed\n", g.dir, g.count, failed);
    if (failed) {
        fprintf(stderr, "advgl gallery: failed:");
        for (size_t i = 0; i < g.count; i++)
            if (!g.items[i].ok)
                fprintf(stderr, " %s", g.items[i].demo->name);
        fputc('\n', stderr);
    }
    free(g.items);
    return failed ? EXIT_RUNTIME : 0;
}

const cli_command cmd_gallery = {
    .name = "gallery",
    .summary = "render every demo headless into PNGs and an index.html",
    .usage = "usage: advgl gallery [--out DIR] [--size WxH] [--frames N] [--jobs N]\n"
             "                     [--demos NAME,...]\n\n"
             "Renders every demo headless, each in its own process, into DIR/NAME.png (default\n"
             "DIR: gallery), and writes DIR/index.html with each picture, its caption, course\n"
             "section and median frame time. A demo that fails is shown with its error (its\n"
             "log is DIR/logs/NAME.log); the others still render. Exits 1 naming the failed\n"
             "demos.\n"
             "  --size WxH   picture size, default 512x512\n"
             "  --frames N   frames per demo (the last is saved), default 3\n"
             "  --jobs N     demos rendered at once, default the number of CPUs\n"
             "  --demos L    only the demos named in the comma-separated list L\n"
             "Prints 'ok NAME TIME' or 'FAIL NAME WHY' per demo on stdout and the progress on\n"
             "stderr: a bar on a terminal, else 'gallery: N demos' at the start and 'gallery:\n"
             "N/N demos in S s' at the end.\n",
    .main = gallery_main,
};
