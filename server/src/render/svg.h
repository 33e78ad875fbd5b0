/* A tiny SVG builder on an aerod_outbuf: elements opened and closed by
 * hand, attributes written through helpers that escape text and format
 * numbers. Pixel coordinates take two decimals ("%.2f"); data-* values go
 * through the JSON number writer's format (6 significant digits), so they
 * read exactly as the JSON reply's numbers. A non-finite number marks the
 * builder as failed instead of being written. */
#ifndef AEROD_SVG_H
#define AEROD_SVG_H

#include <stdbool.h>
#include <stddef.h>
#include "json/jw.h"
#include "json/outbuf.h"

typedef struct {
    aerod_outbuf *out;
    bool non_finite;   /* a NaN or infinity was asked for */
} svg;

void svg_init(svg *s, aerod_outbuf *out);
/* <svg ...> with role="img" and aria-labelledby naming the <title> and
 * <desc> that follow it; id prefixes their ids ("side_view-title"). */
void svg_begin(svg *s, const char *id, double width, double height, const char *title,
               const char *desc);
void svg_end(svg *s);
/* Raw markup (a literal of the caller's, no escaping). */
void svg_raw(svg *s, const char *text);
/* Text content or an attribute value, escaped for XML (& < > " '). */
void svg_escaped(svg *s, const char *text);
/* ` name="value"` with value escaped. */
void svg_attr(svg *s, const char *name, const char *value);
/* ` name="12.34"`: a pixel coordinate. */
void svg_px(svg *s, const char *name, double v);
/* ` name="0.2509"`: a data value in the JSON writer's format. */
void svg_data(svg *s, const char *name, double v);
/* v in the JSON writer's format, NUL-terminated, into buf of
 * SVG_NUMBER_MAX bytes; returns buf. For labels and data values. */
#define SVG_NUMBER_MAX (JW_NUMBER_MAX + 1)
const char *svg_number(double v, char *buf);
/* A pixel coordinate alone ("12.34"), for path data and point lists. */
void svg_coord(svg *s, double v);
/* ` class="cls"` and the class's look (stroke, fill, dashes) as
 * presentation attributes; text: the look of a label of that class. */
void svg_class(svg *s, const char *cls, bool text);
/* <text x y [class] [anchor]>escaped text</text>. anchor may be NULL. */
void svg_text(svg *s, double x, double y, const char *cls, const char *anchor, const char *text);
/* <line x1 y1 x2 y2 class/> */
void svg_line(svg *s, double x1, double y1, double x2, double y2, const char *cls);
/* Everything written, and every number finite. */
bool svg_ok(const svg *s);

#endif
