// Pictures people read: the bitmap font's glyphs, text placement, and query pictures and
// overviews with their caption, outline, minimum size and verdict colours, pixel by pixel.
#include <cmath>
#include <limits>

#include "check.hpp"
#include "visaccess/report/bitmap_font.hpp"
#include "visaccess/report/drawing.hpp"
#include "visaccess/report/query_picture.hpp"

using namespace visaccess;

namespace {

bool pixel_is(const RgbImage& img, int x, int y, Rgb c) {
    const std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 3;
    return img.rgb[i] == c.r && img.rgb[i + 1] == c.g && img.rgb[i + 2] == c.b;
}

std::size_t count_colour(const RgbImage& img, Rgb c) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += pixel_is(img, x, y, c);
    return n;
}

// A w x h footprint: environment everywhere at depth 1, the body over its middle third of
// columns at depth 2, behind the environment (occluded) when `occluded`.
QueryPicture picture(int w, int h, bool occluded) {
    QueryPicture p;
    p.rect = {10, 20, 10 + w, 20 + h};
    const std::size_t n = static_cast<std::size_t>(w) * h;
    p.env_depth.assign(n, 1.0f);
    p.body_depth.assign(n, std::numeric_limits<float>::infinity());
    p.occluded.assign(n, 0);
    for (int y = p.rect.y0; y < p.rect.y1; ++y)
        for (int x = p.rect.x0 + w / 3; x < p.rect.x0 + 2 * w / 3; ++x) {
            p.body_depth[p.index(x, y)] = 2.0f;
            p.occluded[p.index(x, y)] = occluded ? 1 : 0;
        }
    p.depth_range = 3.0f;
    return p;
}

constexpr Rgb yellow{255, 215, 0}, red{230, 20, 20}, green{30, 160, 60};

// The caption strip of `img` holds exactly `caption`'s two lines: every pixel of its text
// rows is ink where draw_text inks those lines (line 2 in `verdict`), background elsewhere.
void check_caption(const RgbImage& img, const QueryCaption& caption, Rgb verdict) {
    const int th = text_height(picture_text_scale), rows = picture_pad + 2 * th + 6;
    RgbImage expected(img.width, rows);
    fill_rect(expected, 0, 0, img.width, rows, picture_caption_background);
    const Rgb marker{1, 2, 3};
    draw_text(expected, picture_pad, picture_pad, caption.line1, picture_text_scale, marker);
    draw_text(expected, picture_pad, picture_pad + th + 6, caption.line2, picture_text_scale, verdict);
    std::size_t wrong = 0, inked = 0;
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < img.width; ++x) {
            const bool line1_ink = pixel_is(expected, x, y, marker);
            const bool background = pixel_is(expected, x, y, picture_caption_background);
            inked += !background;
            if (line1_ink) wrong += pixel_is(img, x, y, picture_caption_background) || pixel_is(img, x, y, verdict);
            else wrong += !pixel_is(img, x, y, background ? picture_caption_background : verdict);
        }
    CHECK(inked > 0);
    CHECK_EQ(wrong, std::size_t{0});
}

}  // namespace

TEST_CASE(font_glyphs_have_their_ink) {
    // 'I': a full vertical bar in the middle column, serifs top and bottom.
    CHECK_EQ(BitmapFont::column('I', 2), 0x7F);
    CHECK_EQ(BitmapFont::column('I', 0), 0x00);
    CHECK_EQ(BitmapFont::column(' ', 2), 0x00);
    // Outside the printable range a '?' is drawn.
    CHECK_EQ(BitmapFont::column('\x01', 3), BitmapFont::column('?', 3));
    CHECK_EQ(BitmapFont::column('A', 5), 0);  // beyond the glyph
}

TEST_CASE(text_lands_where_asked_at_its_scale) {
    RgbImage img(40, 20);
    draw_text(img, 3, 2, "I", 2, {255, 0, 0});
    // 'I' column 2 at scale 2 covers x 7-8, rows 0-6 cover y 2-15.
    CHECK(pixel_is(img, 7, 2, {255, 0, 0}));
    CHECK(pixel_is(img, 8, 15, {255, 0, 0}));
    CHECK(pixel_is(img, 7, 16, {0, 0, 0}));  // row 7 of 'I' has no ink
    CHECK_EQ(count_colour(img, {255, 0, 0}), 4u * (7 + 2 + 2));  // the bar and four serif pixels, 2 x 2 each
    CHECK_EQ(text_width("ab", 2), (2 * BitmapFont::advance - 1) * 2);
    CHECK_EQ(text_width("", 3), 0);
}

TEST_CASE(query_picture_has_minimum_size_caption_and_outline) {
    const QueryPicture p = picture(6, 3, true);
    const RgbImage img = render_query_picture(p, {"scene", "-y", "gripper", 4, 0.0005});
    // A 6 x 3 footprint is scaled up until its panels' shorter edge has 160 pixels.
    CHECK(img.height > 160);
    CHECK(img.width > 3 * 6 * 54);
    // The caption says what the query was and what it found (2 columns x 3 rows occluded),
    // word for word, in red.
    const QueryCaption caption = query_caption(p, {"scene", "-y", "gripper", 4, 0.0005});
    CHECK_EQ(caption.line1, std::string("scene  direction -y  gripper  sample 4"));
    CHECK_EQ(caption.line2, std::string("occluded back-face samples: 6  ->  BLOCKED (gripper cannot pass)"));
    check_caption(img, caption, red);
    // The body's outline is drawn over the environment panel, its occluded samples in red.
    CHECK(count_colour(img, yellow) > 0);
    CHECK(count_colour(img, red) > 54u * 2 * 3 * 54);  // the occluded band, and the caption's verdict line
    CHECK_EQ(count_colour(img, green), 0u);
}

TEST_CASE(free_query_says_so_in_green) {
    const QueryPicture free = picture(300, 200, false);
    const RgbImage img = render_query_picture(free, {"scene", "+x", "object", std::nullopt, 0.001});
    const QueryCaption caption = query_caption(free, {"scene", "+x", "object", std::nullopt, 0.001});
    CHECK_EQ(caption.line2, std::string("occluded back-face samples: 0  ->  FREE (retrievable)"));
    check_caption(img, caption, green);
    CHECK(count_colour(img, green) > 0);  // the verdict line
    CHECK_EQ(count_colour(img, red), 0u);
    CHECK(img.width >= 3 * 300);  // no downscaling of a large footprint
}

TEST_CASE(overview_shows_every_direction) {
    std::vector<OverviewPanel> panels;
    panels.push_back({"-x", picture(30, 60, true), 0.0005, 90, "blocked: 90 samples occluded"});
    panels.push_back({"-y", picture(60, 30, false), 0.0005, 0, "accessible: gripper fits at 9 of 9 samples"});
    const RgbImage img = render_overview("scene", panels);
    CHECK(img.height > 300);             // panels at one display height
    CHECK(img.width > 300 / 60 * 30 + 300 / 30 * 60);
    CHECK(count_colour(img, yellow) > 0);  // the target outlined
    CHECK(count_colour(img, green) > 0);   // the free direction's verdict
    CHECK(count_colour(img, red) > 0);     // the blocked one's samples and verdict
}

int main(int argc, char** argv) { return visaccess::test::run_all(argc, argv); }
