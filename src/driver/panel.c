/* advgl_driver: panels, for demos that show variants side by side. */
#include <advgl/demo.h>

adv_panel adv_demo_panel(const adv_demo_ctx* ctx, int col, int row, int cols, int rows, int gap)
{
    ADV_ASSERT(ctx && cols > 0 && rows > 0 && col >= 0 && col < cols && row >= 0 && row < rows);
    /* Integer edges computed per cell so the cells tile the output exactly. */
    int x0 = ctx->width * col / cols, x1 = ctx->width * (col + 1) / cols;
    int y1 = ctx->height - ctx->height * row / rows,
        y0 = ctx->height - ctx->height * (row + 1) / rows;
    int half = gap / 2;
    x0 += col > 0 ? half : 0, x1 -= col < cols - 1 ? gap - half : 0;
    y1 -= row > 0 ? half : 0, y0 += row < rows - 1 ? gap - half : 0;
    int w = x1 - x0 > 1 ? x1 - x0 : 1, h = y1 - y0 > 1 ? y1 - y0 : 1;
    adv_panel p = { x0, y0, w, h, (float)w / (float)h };
    adv_demo_panel_set(&p);
    return p;
}

void adv_demo_panel_set(const adv_panel* p)
{
    ADV_ASSERT(p && p->width > 0 && p->height > 0);
    glViewport(p->x, p->y, p->width, p->height);
    glScissor(p->x, p->y, p->width, p->height);
    glEnable(GL_SCISSOR_TEST);
}

void adv_demo_panels_end(const adv_demo_ctx* ctx)
{
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, ctx->width, ctx->height);
    glViewport(0, 0, ctx->width, ctx->height);
}
