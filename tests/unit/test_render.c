/* The pictures (server/src/render/): well-formed SVG by libxml2's parser,
 * the side view to the documented scale (nose tip at the left margin, the
 * tail at the length times the scale, the CP marks where the API puts the
 * CPs), one point per Mach number in the plots, names escaped. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <cjson/cJSON.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api/analysis.h"
#include "api/api.h"
#include "cli/read_file.h"
#include "render/render.h"
#include "test_util.h"

static char *BODY;
static size_t BODY_LEN;

static int setup(void **state)
{
    (void)state;
    char why[128];
    BODY = aerod_read_file(AEROD_DATA_DIR "/alpha3.json", &BODY_LEN, why, sizeof why);
    return BODY ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    free(BODY);
    return 0;
}

/* The analysis of a request body; fails the test on any error. */
static aerod_analysis *analysis_of(const char *body, size_t len)
{
    aerod_api_limits lim = aerod_api_default_limits();
    aerod_outbuf out;
    aerod_outbuf_init(&out, 1u << 24);
    aerod_analysis *a = NULL;
    assert_int_equal(aerod_api_analysis(&lim, body, len, &out, &a), 200);
    aerod_outbuf_free(&out);
    assert_non_null(a);
    return a;
}

/* The reply of a route, parsed. */
static cJSON *reply_of(aerod_route route, const char *body, size_t len)
{
    aerod_api_limits lim = aerod_api_default_limits();
    aerod_outbuf out;
    aerod_outbuf_init(&out, 1u << 24);
    assert_int_equal(aerod_api_handle(route, &lim, body, len, &out), 200);
    cJSON *doc = cJSON_Parse(out.data);
    aerod_outbuf_free(&out);
    assert_non_null(doc);
    return doc;
}

static double num_at(const cJSON *doc, const char *a, const char *b)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(doc, a), b);
    assert_true(cJSON_IsNumber(v));
    return v->valuedouble;
}

/* Draws an image and parses it: NULL when the XML is not well-formed. */
static xmlDocPtr render(const aerod_analysis *a, aerod_image img)
{
    aerod_outbuf out;
    aerod_outbuf_init(&out, 1u << 24);
    assert_true(aerod_render_image(a, img, &out));
    xmlDocPtr doc = xmlReadMemory(out.data, (int)out.len, "image.svg", NULL,
                                  XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    aerod_outbuf_free(&out);
    return doc;
}

/* Whether element n's attribute name is want. */
static bool attr_is(xmlNodePtr n, const char *name, const char *want)
{
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    bool hit = v && strcmp((const char *)v, want) == 0;
    xmlFree(v);
    return hit;
}

static xmlNodePtr find_id(xmlNodePtr n, const char *id)
{
    for (; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE)
            continue;
        if (attr_is(n, "id", id))
            return n;
        xmlNodePtr c = find_id(n->children, id);
        if (c)
            return c;
    }
    return NULL;
}

static double attr(xmlNodePtr n, const char *name)
{
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    assert_non_null(v);
    double d = strtod((const char *)v, NULL);
    xmlFree(v);
    return d;
}

static size_t count_elements(xmlNodePtr n, const char *name)
{
    size_t k = 0;
    for (; n; n = n->next)
        if (n->type == XML_ELEMENT_NODE)
            k += (strcmp((const char *)n->name, name) == 0) + count_elements(n->children, name);
    return k;
}

/* Every image of alpha3 parses, is an accessible image with its title and
 * description, and the reply of the route holds them all. */
static void test_well_formed(void **state)
{
    (void)state;
    aerod_analysis *a = analysis_of(BODY, BODY_LEN);
    cJSON *reply = reply_of(AEROD_ROUTE_RENDER, BODY, BODY_LEN);
    const cJSON *plots = cJSON_GetObjectItemCaseSensitive(reply, "plots");
    for (int i = 0; i < AEROD_IMAGE_COUNT; ++i) {
        aerod_image img = (aerod_image)i;
        assert_true(aerod_image_available(a, img));
        xmlDocPtr doc = render(a, img);
        assert_non_null(doc);
        xmlNodePtr root = xmlDocGetRootElement(doc);
        assert_string_equal((const char *)root->name, "svg");
        xmlChar *role = xmlGetProp(root, (const xmlChar *)"role");
        xmlChar *labels = xmlGetProp(root, (const xmlChar *)"aria-labelledby");
        assert_string_equal((const char *)role, "img");
        char want[64];
        snprintf(want, sizeof want, "%s-title %s-desc", aerod_image_name(img),
                 aerod_image_name(img));
        assert_string_equal((const char *)labels, want);
        xmlFree(role);
        xmlFree(labels);
        assert_int_equal(count_elements(root, "title"), 1);
        assert_int_equal(count_elements(root, "desc"), 1);
        xmlFreeDoc(doc);
        const cJSON *s = i == AEROD_IMAGE_SIDE_VIEW
                             ? cJSON_GetObjectItemCaseSensitive(reply, "side_view")
                             : cJSON_GetObjectItemCaseSensitive(plots, aerod_image_name(img));
        assert_true(cJSON_IsString(s));
        assert_memory_equal(s->valuestring, "<svg ", 5);
    }
    cJSON_Delete(reply);
    aerod_analysis_free(a);
}

/* The side view's scale: (960 - 2 x 40) user units over the vehicle's
 * length, the nose tip at x = 40, the tail at 40 + L k, and the CP marks at
 * the API's CPs (the reply's numbers, in mm) to half a user unit. */
static void test_side_view_scale(void **state)
{
    (void)state;
    aerod_analysis *a = analysis_of(BODY, BODY_LEN);
    cJSON *reply = reply_of(AEROD_ROUTE_ANALYZE, BODY, BODY_LEN);
    double length = num_at(reply, "vehicle", "length") / 1000;   /* alpha3 is in mm */
    double cp_b = num_at(reply, "barrowman", "cp") / 1000;
    const cJSON *ext = cJSON_GetObjectItemCaseSensitive(reply, "extended");
    double cp_e = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(ext, "cp"), 0)->valuedouble /
                  1000;   /* the sweep's first Mach, its lowest (0.1) */
    double k = (AEROD_SIDE_WIDTH - 2 * AEROD_SIDE_MARGIN) / length;
    assert_rel(aerod_side_scale(a), k, 1e-9);

    xmlDocPtr doc = render(a, AEROD_IMAGE_SIDE_VIEW);
    assert_non_null(doc);
    xmlNodePtr root = xmlDocGetRootElement(doc);
    assert_near(attr(root, "width"), 960, 1e-9);
    xmlNodePtr mark = find_id(root, "cp-barrowman");
    assert_non_null(mark);
    assert_near(attr(mark, "x1"), 40 + cp_b * k, 0.5);
    assert_near(attr(mark, "x2"), 40 + cp_b * k, 0.5);
    assert_rel(attr(mark, "data-x-m"), cp_b, 1e-5);
    mark = find_id(root, "cp-extended");
    assert_non_null(mark);
    assert_near(attr(mark, "x1"), 40 + cp_e * k, 0.5);
    mark = find_id(root, "cg-launch");
    assert_non_null(mark);
    assert_near(attr(mark, "x1"), 40 + 0.175 * k, 0.5);
    mark = find_id(root, "cg-burnout");
    assert_non_null(mark);
    assert_near(attr(mark, "x1"), 40 + 0.165 * k, 0.5);
    assert_rel(attr(find_id(root, "vehicle"), "data-scale"), k, 1e-5);

    /* The outline's extent: "M x y L x y ... Z". */
    xmlNodePtr body = find_id(root, "body-outline");
    assert_non_null(body);
    xmlChar *d = xmlGetProp(body, (const xmlChar *)"d");
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    int pairs = 0;
    for (const char *p = (const char *)d; *p;) {
        if (*p == 'M' || *p == 'L') {
            char *end;
            double x = strtod(p + 1, &end), y = strtod(end, &end);
            xmin = fmin(xmin, x);
            xmax = fmax(xmax, x);
            ymin = fmin(ymin, y);
            ymax = fmax(ymax, y);
            pairs++;
            p = end;
        } else {
            p++;
        }
    }
    xmlFree(d);
    assert_true(pairs > 50);
    assert_near(xmin, AEROD_SIDE_MARGIN, 0.01);
    assert_near(xmax, AEROD_SIDE_MARGIN + length * k, 0.01);
    assert_near(xmax, AEROD_SIDE_WIDTH - AEROD_SIDE_MARGIN, 0.01);
    assert_near(ymax - ymin, 0.024 * k, 0.02);   /* the body's 24 mm diameter */

    /* The upper fin: root at the body (radius 12 mm), tip 50 mm out, root
     * chord from 250 to 300 mm. */
    xmlNodePtr fin = find_id(root, "fin-set-0-upper");
    assert_non_null(fin);
    double axis = attr(find_id(root, "vehicle"), "data-axis-y");
    xmlChar *pts = xmlGetProp(fin, (const xmlChar *)"points");
    double fx[4], fy[4];
    const char *p = (const char *)pts;
    for (int i = 0; i < 4; ++i) {
        char *end;
        fx[i] = strtod(p, &end);
        fy[i] = strtod(end + 1, &end);
        p = end;
    }
    xmlFree(pts);
    assert_near(fx[0], 40 + 0.250 * k, 0.01);
    assert_near(fy[0], axis - 0.012 * k, 0.01);
    assert_near(fx[1], 40 + 0.270 * k, 0.01);   /* sweep length 20 mm */
    assert_near(fy[1], axis - 0.062 * k, 0.01);
    assert_near(fx[3], 40 + 0.300 * k, 0.01);
    xmlFreeDoc(doc);
    cJSON_Delete(reply);
    aerod_analysis_free(a);
}

/* One circle per Mach number of the request in the CN_alpha plot, at the
 * extended method's values. */
static void test_points_per_mach(void **state)
{
    (void)state;
    aerod_analysis *a = analysis_of(BODY, BODY_LEN);
    cJSON *reply = reply_of(AEROD_ROUTE_ANALYZE, BODY, BODY_LEN);
    const cJSON *ext = cJSON_GetObjectItemCaseSensitive(reply, "extended");
    const cJSON *mach = cJSON_GetObjectItemCaseSensitive(ext, "mach");
    const cJSON *cna = cJSON_GetObjectItemCaseSensitive(ext, "cn_alpha");
    int n = cJSON_GetArraySize(mach);
    assert_int_equal(n, 5);   /* 0.1 to 0.5 by 0.1 */
    xmlDocPtr doc = render(a, AEROD_IMAGE_CN_ALPHA);
    assert_non_null(doc);
    xmlNodePtr root = xmlDocGetRootElement(doc);
    xmlNodePtr series = find_id(root, "series-extended");
    assert_non_null(series);
    assert_int_equal(count_elements(series->children, "circle"), (size_t)n);
    assert_int_equal(count_elements(root, "circle"), (size_t)n);   /* Barrowman: a line */
    assert_non_null(find_id(root, "band-extended"));
    assert_non_null(find_id(root, "series-barrowman"));
    assert_non_null(find_id(root, "legend"));
    int i = 0;
    for (xmlNodePtr c = series->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE || strcmp((const char *)c->name, "circle") != 0)
            continue;
        assert_rel(attr(c, "data-mach"), cJSON_GetArrayItem(mach, i)->valuedouble, 1e-9);
        assert_rel(attr(c, "data-value"), cJSON_GetArrayItem(cna, i)->valuedouble, 1e-9);
        i++;
    }
    xmlFreeDoc(doc);
    /* The angle plots: one point per angle (six). */
    doc = render(a, AEROD_IMAGE_ALPHA_CN);
    assert_non_null(doc);
    assert_int_equal(count_elements(xmlDocGetRootElement(doc), "circle"), 6);
    xmlFreeDoc(doc);
    cJSON_Delete(reply);
    aerod_analysis_free(a);
}

/* The plot's scale from its tick labels: each label's value and the
 * position of the grid line before it (x1 for the x axis, y1 for y); the
 * first and last label give the linear map. */
typedef struct {
    double v0, p0, v1, p1;
} scale;

static void tick_scale(xmlNodePtr n, const char *cls, const char *pos, scale *s, int *seen)
{
    for (; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE)
            continue;
        if (attr_is(n, "class", cls)) {
            xmlChar *text = xmlNodeGetContent(n);
            double v = strtod((const char *)text, NULL),
                   at = attr(xmlPreviousElementSibling(n), pos);
            xmlFree(text);
            if (*seen == 0) {
                s->v0 = v;
                s->p0 = at;
            }
            s->v1 = v;
            s->p1 = at;
            ++*seen;
        }
        tick_scale(n->children, cls, pos, s, seen);
    }
}

static double map(const scale *s, double v)
{
    return s->p0 + (v - s->v0) * (s->p1 - s->p0) / (s->v1 - s->v0);
}

/* Whether the polygon has a vertex within 0.05 units of (x, y). */
static bool has_vertex(xmlNodePtr polygon, double x, double y)
{
    xmlChar *pts = xmlGetProp(polygon, (const xmlChar *)"points");
    bool hit = false;
    for (const char *p = (const char *)pts; *p;) {
        char *end;
        double vx = strtod(p, &end), vy = strtod(end + 1, &end);
        hit = hit || (fabs(vx - x) <= 0.05 && fabs(vy - y) <= 0.05);
        p = end;
    }
    xmlFree(pts);
    return hit;
}

/* The margins' uncertainty drawn where the analysis puts it. alpha3 gives
 * no tolerance and flies subsonic, so Barrowman's band is its measured CP
 * error alone: 0.5144 cal (validation/bounds.json, subsonic, barrowman,
 * cp mean), 0.5144 x 24 mm = 12.3456 mm each side of its CP in the side
 * view, 2 x 0.0123456 m x (880 / 0.3 m) = 72.43 units wide. In the margin
 * plot each Mach's band runs from margin - band to margin + band, at the
 * scale the tick labels give, and Barrowman's is a strip over the sweep. */
static void test_uncertainty_bands(void **state)
{
    (void)state;
    aerod_analysis *a = analysis_of(BODY, BODY_LEN);
    assert_true(a->has_unc);
    assert_int_equal(a->n_unc, 6);   /* Barrowman, then Mach 0.1 to 0.5 */
    const aero_unc_point *b0 = &a->unc[0];
    assert_near(b0->band, 0.5144, 1e-9);
    xmlDocPtr doc = render(a, AEROD_IMAGE_SIDE_VIEW);
    assert_non_null(doc);
    xmlNodePtr root = xmlDocGetRootElement(doc);
    xmlNodePtr band = find_id(root, "cp-barrowman-band");
    assert_non_null(band);
    double k = 880 / 0.3;
    assert_near(attr(band, "width"), 72.43, 0.01);
    assert_near(attr(band, "x"), 40 + (b0->cp - 0.0123456) * k, 0.01);
    assert_rel(attr(band, "data-band-m"), 0.0123456, 1e-5);
    assert_non_null(find_id(root, "cp-extended-band"));
    assert_non_null(find_id(root, "caption-band"));
    xmlFreeDoc(doc);

    doc = render(a, AEROD_IMAGE_MARGIN);
    assert_non_null(doc);
    root = xmlDocGetRootElement(doc);
    scale sx = {0}, sy = {0};
    int nx = 0, ny = 0;
    tick_scale(root, "x-tick", "x1", &sx, &nx);
    tick_scale(root, "y-tick", "y1", &sy, &ny);
    assert_true(nx >= 2 && ny >= 2);
    xmlNodePtr ext = find_id(root, "band-extended"), bar = find_id(root, "band-barrowman");
    assert_non_null(ext);
    assert_non_null(bar);
    for (size_t i = 1; i < a->n_unc; ++i) {
        const aero_unc_point *pt = &a->unc[i];
        assert_true(has_vertex(ext, map(&sx, pt->mach), map(&sy, pt->margin + pt->band)));
        assert_true(has_vertex(ext, map(&sx, pt->mach), map(&sy, pt->margin - pt->band)));
    }
    const double ends[] = {0.1, 0.5};   /* the sweep's first and last Mach */
    for (size_t i = 0; i < 2; ++i) {
        assert_true(has_vertex(bar, map(&sx, ends[i]), map(&sy, b0->margin + 0.5144)));
        assert_true(has_vertex(bar, map(&sx, ends[i]), map(&sy, b0->margin - 0.5144)));
    }
    assert_non_null(find_id(root, "legend-band"));
    xmlFreeDoc(doc);
    aerod_analysis_free(a);
}

/* alpha3 with its burnout CG 10 mm aft of the launch CG (185 mm) and a
 * peak Mach of 0.3 in its 0.1-0.5 sweep: the margin plot's band is drawn
 * around the burnout curve (the aft-most CG, the lowest margin) and only
 * over the envelope, Mach 0.1 to 0.3, each point's margin the burnout
 * margin of the plain analysis. */
static void test_bands_at_burnout_and_peak(void **state)
{
    (void)state;
    static const char body[] =
        "{\"vehicle\": {\"units\": \"mm\","
        " \"nose\": {\"shape\": \"tangent_ogive\", \"length\": 70, \"diameter\": 24},"
        " \"body\": [{\"type\": \"tube\", \"length\": 230, \"diameter\": 24}],"
        " \"fin_sets\": [{\"count\": 3, \"root_chord\": 50, \"tip_chord\": 30, \"span\": 50,"
        " \"sweep_length\": 20, \"position\": 250}],"
        " \"mass\": {\"cg\": 175, \"cg_burnout\": 185}},"
        " \"conditions\": {\"mach\": {\"from\": 0.1, \"to\": 0.5, \"step\": 0.1}},"
        " \"flight\": {\"peak_mach\": 0.3}}";
    aerod_analysis *a = analysis_of(body, sizeof body - 1);
    assert_true(a->has_unc);
    assert_int_equal(a->n_unc, 4);   /* Barrowman, then Mach 0.1 to 0.3 */
    for (size_t i = 1; i < a->n_unc; ++i)
        assert_near(a->unc[i].margin, a->mach[i - 1].margin_burnout.calibers, 1e-12);
    xmlDocPtr doc = render(a, AEROD_IMAGE_MARGIN);
    assert_non_null(doc);
    xmlNodePtr root = xmlDocGetRootElement(doc);
    scale sx = {0}, sy = {0};
    int nx = 0, ny = 0;
    tick_scale(root, "x-tick", "x1", &sx, &nx);
    tick_scale(root, "y-tick", "y1", &sy, &ny);
    assert_true(nx >= 2 && ny >= 2);
    assert_null(find_id(root, "band-extended"));
    xmlNodePtr ext = find_id(root, "band-extended-burnout");
    assert_non_null(ext);
    for (size_t i = 1; i < a->n_unc; ++i) {
        const aero_unc_point *pt = &a->unc[i];
        assert_true(has_vertex(ext, map(&sx, pt->mach), map(&sy, pt->margin + pt->band)));
        assert_true(has_vertex(ext, map(&sx, pt->mach), map(&sy, pt->margin - pt->band)));
    }
    /* nothing past the peak: every vertex at or before Mach 0.3 */
    xmlChar *pts = xmlGetProp(ext, (const xmlChar *)"points");
    for (const char *p = (const char *)pts; *p;) {
        char *end;
        double vx = strtod(p, &end);
        strtod(end + 1, &end);
        assert_true(vx <= map(&sx, 0.3) + 0.05);
        p = end;
    }
    xmlFree(pts);
    xmlFreeDoc(doc);
    aerod_analysis_free(a);
}

/* A name with markup is text in the title; a vehicle without a CG has no
 * margin plot and no CG marks. */
static void test_escaping_and_availability(void **state)
{
    (void)state;
    const char *from = "\"Small three-fin model rocket\"";
    const char *at = strstr(BODY, from);
    assert_non_null(at);
    char *body = malloc(BODY_LEN + 64);
    assert_non_null(body);
    size_t head = (size_t)(at - BODY);
    memcpy(body, BODY, head);
    const char *name = "\"A <b>&amp; 'c' \\\"d\\\"</b>\"";
    strcpy(body + head, name);
    strcat(body, at + strlen(from));
    /* No CG at all: the mass block gone. */
    char *mass = strstr(body, "\"mass\": {");
    assert_non_null(mass);
    char *close = strchr(mass, '}');
    memmove(mass, close + 3, strlen(close + 3) + 1);   /* past "}, " */
    aerod_analysis *a = analysis_of(body, strlen(body));
    free(body);
    xmlDocPtr doc = render(a, AEROD_IMAGE_SIDE_VIEW);
    assert_non_null(doc);
    xmlNodePtr root = xmlDocGetRootElement(doc);
    xmlNodePtr title = find_id(root, "side_view-title");
    assert_non_null(title);
    xmlChar *text = xmlNodeGetContent(title);
    assert_string_equal((const char *)text, "Side view: A <b>&amp; 'c' \"d\"</b>");
    xmlFree(text);
    assert_null(find_id(root, "cg-launch"));
    assert_non_null(find_id(root, "cp-barrowman"));
    assert_null(find_id(root, "cp-barrowman-band"));   /* no margin, no band */
    assert_null(find_id(root, "caption-band"));
    xmlFreeDoc(doc);
    assert_false(aerod_image_available(a, AEROD_IMAGE_MARGIN));
    aerod_analysis_free(a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_well_formed),
        cmocka_unit_test(test_side_view_scale),
        cmocka_unit_test(test_points_per_mach),
        cmocka_unit_test(test_uncertainty_bands),
        cmocka_unit_test(test_bands_at_burnout_and_peak),
        cmocka_unit_test(test_escaping_and_availability),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
