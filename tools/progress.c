/* The progress line of the long commands (tile, gallery, roamgen): see cli.h. */
#include "cli.h"

#include <stdio.h>
#include <unistd.h>

enum { BAR = 30 };

static void draw(cli_progress* p)
{
    char bar[BAR + 1];
    uint64_t count = p->count ? p->count : 1;
    int full = (int)(p->done * BAR / count);
    for (int i = 0; i < BAR; i++)
        bar[i] = i < full ? '#' : '.';
    bar[BAR] = '\0';
    fprintf(stderr, "\r%s %llu/%llu [%s] %3d%%", p->label, (unsigned long long)p->done,
            (unsigned long long)p->count, bar, (int)(p->done * 100 / count));
    fflush(stderr);
    p->drawn = (int)(p->done * 1000 / count);
    p->last_draw = adv_time_seconds();
    p->shown = true;
}

void cli_progress_begin(cli_progress* p, const char* label, const char* unit, uint64_t count)
{
    *p = (cli_progress){ .label = label,
                         .unit = unit,
                         .count = count,
                         .drawn = -1,
                         .tty = isatty(fileno(stderr)) == 1,
                         .t0 = adv_time_seconds() };
    if (p->tty) {
        draw(p);
    } else {
        fprintf(stderr, "%s: %llu %s\n", label, (unsigned long long)count, unit);
        fflush(stderr);
    }
}

void cli_progress_set(cli_progress* p, uint64_t done)
{
    p->done = done;
    if (!p->tty)
        return;
    uint64_t count = p->count ? p->count : 1;
    int permille = (int)(done * 1000 / count);
    /* Redrawn when it changes visibly, at most 20 times a second, and at the end. */
    if (done == p->count || !p->shown ||
        (permille != p->drawn && adv_time_seconds() - p->last_draw >= 0.05))
        draw(p);
}

void cli_progress_clear(cli_progress* p)
{
    if (!p->tty || !p->shown)
        return;
    fprintf(stderr, "\r%*s\r", BAR + 40, "");
    fflush(stderr);
    p->shown = false;
}

void cli_progress_end(cli_progress* p)
{
    double seconds = adv_time_seconds() - p->t0;
    if (p->tty) {
        draw(p);
        fprintf(stderr, " %.1f s\n", seconds);
    } else if (p->done == p->count) {
        fprintf(stderr, "%s: %llu/%llu %s in %.1f s\n", p->label, (unsigned long long)p->done,
                (unsigned long long)p->count, p->unit, seconds);
    } else {
        fprintf(stderr, "%s: stopped at %llu/%llu %s after %.1f s\n", p->label,
                (unsigned long long)p->done, (unsigned long long)p->count, p->unit, seconds);
    }
    fflush(stderr);
}
