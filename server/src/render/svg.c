#include "render/svg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void svg_init(svg *s, aerod_outbuf *out)
{
    s->out = out;
    s->non_finite = false;
}

void svg_raw(svg *s, const char *text) { aerod_outbuf_append(s->out, text, strlen(text)); }

void svg_escaped(svg *s, const char *text)
{
    const char *run = text;
    for (; *text; ++text) {
        const char *esc = NULL;
        switch (*text) {
        case '&': esc = "&amp;"; break;
        case '<': esc = "&lt;"; break;
        case '>': esc = "&gt;"; break;
        case '"': esc = "&quot;"; break;
        case '\'': esc = "&apos;"; break;
        default:
            /* XML 1.0 has no control characters but tab, newline and return. */
            if ((unsigned char)*text < 0x20 && *text != '\t' && *text != '\n' && *text != '\r')
                esc = " ";
            break;
        }
        if (!esc)
            continue;
        aerod_outbuf_append(s->out, run, (size_t)(text - run));
        svg_raw(s, esc);
        run = text + 1;
    }
    aerod_outbuf_append(s->out, run, (size_t)(text - run));
}

void svg_attr(svg *s, const char *name, const char *value)
{
    svg_raw(s, " ");
    svg_raw(s, name);
    svg_raw(s, "=\"");
    svg_escaped(s, value);
    svg_raw(s, "\"");
}

void svg_coord(svg *s, double v)
{
    if (!isfinite(v)) {
        s->non_finite = true;
        v = 0;
    }
    char buf[48];
    int n = snprintf(buf, sizeof buf, "%.2f", v);
    if (strcmp(buf, "-0.00") == 0)
        n = snprintf(buf, sizeof buf, "0.00");
    aerod_outbuf_append(s->out, buf, (size_t)n);
}

void svg_px(svg *s, const char *name, double v)
{
    svg_raw(s, " ");
    svg_raw(s, name);
    svg_raw(s, "=\"");
    svg_coord(s, v);
    svg_raw(s, "\"");
}

const char *svg_number(double v, char *buf)
{
    buf[jw_format_number(v, buf)] = '\0';
    return buf;
}

void svg_data(svg *s, const char *name, double v)
{
    char buf[SVG_NUMBER_MAX];
    if (!isfinite(v)) {
        s->non_finite = true;
        v = 0;
    }
    svg_number(v, buf);
    svg_attr(s, name, buf);
}

void svg_begin(svg *s, const char *id, double width, double height, const char *title,
               const char *desc)
{
    char ids[160];
    snprintf(ids, sizeof ids, "%s-title %s-desc", id, id);
    svg_raw(s, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"");
    svg_attr(s, "id", id);
    svg_px(s, "width", width);
    svg_px(s, "height", height);
    svg_raw(s, " viewBox=\"0 0 ");
    svg_coord(s, width);
    svg_raw(s, " ");
    svg_coord(s, height);
    svg_raw(s, "\" role=\"img\"");
    svg_attr(s, "aria-labelledby", ids);
    svg_raw(s, " font-family=\"sans-serif\" font-size=\"12\">\n<title");
    snprintf(ids, sizeof ids, "%s-title", id);
    svg_attr(s, "id", ids);
    svg_raw(s, ">");
    svg_escaped(s, title);
    svg_raw(s, "</title>\n<desc");
    snprintf(ids, sizeof ids, "%s-desc", id);
    svg_attr(s, "id", ids);
    svg_raw(s, ">");
    svg_escaped(s, desc);
    svg_raw(s, "</desc>\n");
}

void svg_end(svg *s) { svg_raw(s, "</svg>\n"); }

/* How each class looks, as presentation attributes rather than a <style>
 * sheet: a page that inlines the image keeps its look under a
 * Content-Security-Policy without inline styles, and no rule leaks into
 * the page. */
typedef struct {
    const char *cls, *line, *text;
} svg_look;

static const svg_look looks[] = {
    {"cg", " stroke=\"#1a7f37\" stroke-width=\"2\"", " fill=\"#1a7f37\""},
    {"cg-burnout", " stroke=\"#1a7f37\" stroke-width=\"2\" stroke-dasharray=\"4 3\"",
     " fill=\"#1a7f37\""},
    {"cp-barrowman", " stroke=\"#cf222e\" stroke-width=\"2\"", " fill=\"#cf222e\""},
    {"cp-extended", " stroke=\"#8250df\" stroke-width=\"2\" stroke-dasharray=\"6 3\"",
     " fill=\"#8250df\""},
    {"joint", " stroke=\"#1f3a5f\" stroke-width=\"0.75\"", ""},
    {"axis", " stroke=\"#888\" stroke-dasharray=\"8 4\"", ""},
    {"grid", " stroke=\"#e5e5e5\"", ""},
    {"tick", " stroke=\"#000\"", ""},
};

void svg_class(svg *s, const char *cls, bool text)
{
    svg_attr(s, "class", cls);
    for (size_t i = 0; i < sizeof looks / sizeof looks[0]; i++)
        if (strcmp(looks[i].cls, cls) == 0)
            svg_raw(s, text ? looks[i].text : looks[i].line);
}

void svg_text(svg *s, double x, double y, const char *cls, const char *anchor, const char *text)
{
    svg_raw(s, "<text");
    svg_px(s, "x", x);
    svg_px(s, "y", y);
    if (cls)
        svg_class(s, cls, true);
    if (anchor)
        svg_attr(s, "text-anchor", anchor);
    svg_raw(s, ">");
    svg_escaped(s, text);
    svg_raw(s, "</text>\n");
}

void svg_line(svg *s, double x1, double y1, double x2, double y2, const char *cls)
{
    svg_raw(s, "<line");
    svg_px(s, "x1", x1);
    svg_px(s, "y1", y1);
    svg_px(s, "x2", x2);
    svg_px(s, "y2", y2);
    if (cls)
        svg_class(s, cls, false);
    svg_raw(s, "/>\n");
}

bool svg_ok(const svg *s) { return !s->out->failed && !s->non_finite; }
