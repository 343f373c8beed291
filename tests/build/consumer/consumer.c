/* Uses one function from each layer; exits 0 when the installed library works. */
#include <advgl/context.h>
#include <advgl/gl.h>
#include <advgl/image.h>
#include <advgl/png.h>

#include <stdio.h>
#include <string.h>

int main(int argc, char** argv)
{
    adv_image img = { 0 };
    if (adv_image_init(&img, 4, 3, 4, ADV_PIXEL_U8, NULL) != ADV_OK)
        return 1;
    adv_image_set(&img, 1, 1, 0, 1.0f);
    int ok = adv_png_write(argc > 1 ? argv[1] : "consumer.png", &img, NULL) == ADV_OK;
    adv_image_deinit(&img);
    adv_platform p;
    ok = ok && adv_platform_parse(&p, "egl-surfaceless") && p == ADV_PLATFORM_EGL_SURFACELESS;
    ok = ok && strcmp(adv_gl_enum_name(GL_INVALID_ENUM), "GL_INVALID_ENUM") == 0;
    printf("consumer: %s\n", ok ? "ok" : "FAILED");
    return ok ? 0 : 1;
}
