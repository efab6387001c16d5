#include "visaccess/report/contact_sheet.hpp"

#include <cctype>
#include <cstdio>

namespace visaccess {
namespace {

std::string html(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

// A relative path as a URL: unreserved characters and '/' kept, the rest %XX.
std::string url(const std::string& path) {
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') {
            out += static_cast<char>(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            out += hex;
        }
    }
    return out;
}

}  // namespace

std::string contact_sheet_html(const std::string& title, const std::vector<ContactSheetEntry>& entries) {
    std::size_t accessible = 0, failed = 0;
    for (const ContactSheetEntry& e : entries) {
        failed += e.failed;
        accessible += !e.failed && e.answer.rfind("accessible", 0) == 0;
    }
    std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html(title) +
                       "</title>\n<style>\n"
                       "body { font-family: sans-serif; margin: 1.5em; background: #f4f4f6; color: #222; }\n"
                       ".sheet { display: flex; flex-wrap: wrap; gap: 1em; }\n"
                       "figure { margin: 0; padding: 0.6em; background: #fff; border: 1px solid #ccc; width: 480px; }\n"
                       "figure img { width: 480px; height: auto; display: block; }\n"
                       "figcaption { margin-top: 0.4em; font-size: 0.9em; }\n"
                       ".accessible { color: #1a7f37; } .blocked { color: #b42318; } .failed { color: #b42318; font-weight: bold; }\n"
                       "</style>\n</head>\n<body>\n<h1>" + html(title) + "</h1>\n<p>" +
                       std::to_string(entries.size()) + " scenes: " + std::to_string(accessible) + " accessible, " +
                       std::to_string(entries.size() - accessible - failed) + " not accessible, " +
                       std::to_string(failed) + " failed. Each picture: the workspace, planes (tan), obstacles (grey), "
                       "octree cells (by level), captured points, objects (blue), the target (gold); arrows at the "
                       "target per access direction (green accessible, orange gripper blocked, red not retrievable), "
                       "the gripper at the chosen sample.</p>\n<div class=\"sheet\">\n";
    for (const ContactSheetEntry& e : entries) {
        const std::string cls = e.failed ? "failed" : e.answer.rfind("accessible", 0) == 0 ? "accessible" : "blocked";
        page += "<figure id=\"" + html(e.scene) + "\">\n";
        if (!e.picture.empty())
            page += "<a href=\"" + url(e.picture) + "\"><img src=\"" + url(e.picture) + "\" alt=\"" + html(e.scene) + "\"></a>\n";
        page += "<figcaption><b>" + html(e.scene) + "</b> <small>(" + html(e.file) + ")</small><br>\n<span class=\"" + cls +
                "\">" + html(e.answer) + "</span>";
        if (!e.result.empty()) page += " &middot; <a href=\"" + url(e.result) + "\">result JSON</a>";
        page += "</figcaption>\n</figure>\n";
    }
    page += "</div>\n</body>\n</html>\n";
    return page;
}

}  // namespace visaccess
