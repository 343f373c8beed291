/* advgl_geom: GL's default material and the course's table of materials (see
 * advgl/materials.h). */
#include <advgl/materials.h>

#include <string.h>

adv_material adv_material_default(void)
{
    return (adv_material){ .ambient = { 0.2f, 0.2f, 0.2f, 1.0f },
                           .diffuse = { 0.8f, 0.8f, 0.8f, 1.0f },
                           .specular = { 0.0f, 0.0f, 0.0f, 1.0f },
                           .emission = { 0.0f, 0.0f, 0.0f, 1.0f },
                           .shininess = 0.0f };
}

/* One row of the course's table: ambient, diffuse and specular RGB, the alpha the table
 * gives all three, and GL_SHININESS. The table has no emission column; it is GL's default. */
#define ROW(n, ar, ag, ab, dr, dg, db, sr, sg, sb, alpha, shin)                                    \
    {                                                                                              \
        n,                                                                                         \
        {                                                                                          \
            .ambient = { ar, ag, ab, alpha }, .diffuse = { dr, dg, db, alpha },                    \
            .specular = { sr, sg, sb, alpha }, .emission = { 0.0f, 0.0f, 0.0f, 1.0f },             \
            .shininess = shin                                                                      \
        }                                                                                          \
    }

/* Course section 8.6, "Choosing Material Properties", table "Parameters for Common
 * Materials" (table 3 of the 1998 notes; table 7, section 10.8, in 1999 and 2000), row by
 * row. Its GL_SHININESS column is already GL's 0-128 exponent. */
static const adv_named_material table[] = {
    ROW("brass", 0.329412f, 0.223529f, 0.027451f, 0.780392f, 0.568627f, 0.113725f, 0.992157f,
        0.941176f, 0.807843f, 1.0f, 27.8974f),
    ROW("bronze", 0.2125f, 0.1275f, 0.054f, 0.714f, 0.4284f, 0.18144f, 0.393548f, 0.271906f,
        0.166721f, 1.0f, 25.6f),
    ROW("polished_bronze", 0.25f, 0.148f, 0.06475f, 0.4f, 0.2368f, 0.1036f, 0.774597f, 0.458561f,
        0.200621f, 1.0f, 76.8f),
    ROW("chrome", 0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.774597f, 0.774597f, 0.774597f, 1.0f,
        76.8f),
    ROW("copper", 0.19125f, 0.0735f, 0.0225f, 0.7038f, 0.27048f, 0.0828f, 0.256777f, 0.137622f,
        0.086014f, 1.0f, 12.8f),
    ROW("polished_copper", 0.2295f, 0.08825f, 0.0275f, 0.5508f, 0.2118f, 0.066f, 0.580594f,
        0.223257f, 0.0695701f, 1.0f, 51.2f),
    ROW("gold", 0.24725f, 0.1995f, 0.0745f, 0.75164f, 0.60648f, 0.22648f, 0.628281f, 0.555802f,
        0.366065f, 1.0f, 51.2f),
    ROW("polished_gold", 0.24725f, 0.2245f, 0.0645f, 0.34615f, 0.3143f, 0.0903f, 0.797357f,
        0.723991f, 0.208006f, 1.0f, 83.2f),
    ROW("pewter", 0.105882f, 0.058824f, 0.113725f, 0.427451f, 0.470588f, 0.541176f, 0.333333f,
        0.333333f, 0.521569f, 1.0f, 9.84615f),
    ROW("silver", 0.19225f, 0.19225f, 0.19225f, 0.50754f, 0.50754f, 0.50754f, 0.508273f, 0.508273f,
        0.508273f, 1.0f, 51.2f),
    ROW("polished_silver", 0.23125f, 0.23125f, 0.23125f, 0.2775f, 0.2775f, 0.2775f, 0.773911f,
        0.773911f, 0.773911f, 1.0f, 89.6f),
    ROW("emerald", 0.0215f, 0.1745f, 0.0215f, 0.07568f, 0.61424f, 0.07568f, 0.633f, 0.727811f,
        0.633f, 0.55f, 76.8f),
    ROW("jade", 0.135f, 0.2225f, 0.1575f, 0.54f, 0.89f, 0.63f, 0.316228f, 0.316228f, 0.316228f,
        0.95f, 12.8f),
    ROW("obsidian", 0.05375f, 0.05f, 0.06625f, 0.18275f, 0.17f, 0.22525f, 0.332741f, 0.328634f,
        0.346435f, 0.82f, 38.4f),
    ROW("pearl", 0.25f, 0.20725f, 0.20725f, 1.0f, 0.829f, 0.829f, 0.296648f, 0.296648f, 0.296648f,
        0.922f, 11.264f),
    ROW("ruby", 0.1745f, 0.01175f, 0.01175f, 0.61424f, 0.04136f, 0.04136f, 0.727811f, 0.626959f,
        0.626959f, 0.55f, 76.8f),
    ROW("turquoise", 0.1f, 0.18725f, 0.1745f, 0.396f, 0.74151f, 0.69102f, 0.297254f, 0.30829f,
        0.306678f, 0.8f, 12.8f),
    ROW("black_plastic", 0.0f, 0.0f, 0.0f, 0.01f, 0.01f, 0.01f, 0.50f, 0.50f, 0.50f, 1.0f, 32.0f),
    ROW("black_rubber", 0.02f, 0.02f, 0.02f, 0.01f, 0.01f, 0.01f, 0.4f, 0.4f, 0.4f, 1.0f, 10.0f),
};

const adv_named_material* adv_materials(size_t* count)
{
    ADV_ASSERT(count);
    *count = sizeof table / sizeof table[0];
    return table;
}

const adv_material* adv_material_find(const char* name)
{
    ADV_ASSERT(name);
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (strcmp(table[i].name, name) == 0)
            return &table[i].material;
    return NULL;
}
