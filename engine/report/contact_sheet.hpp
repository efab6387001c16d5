#pragma once
// The contact sheet of a batch of analyses (analyze --scene-pictures DIR: DIR/index.html):
// one plain static HTML page, no script, with each scene's picture, its answer and a link
// to its result JSON, for the person who adds a fixture to look over them all at once.
#include <string>
#include <vector>

namespace visaccess {

struct ContactSheetEntry {
    std::string scene;    // the scene's name
    std::string file;     // the scene file, as given
    std::string picture;  // the PNG, relative to the page ("" when the scene failed)
    std::string answer;   // "accessible along -y (sample 4)", or the error
    std::string result;   // the result JSON, relative to the page ("" when none was written)
    bool failed = false;
};

// The page; every text HTML-escaped, every path URL-escaped.
std::string contact_sheet_html(const std::string& title, const std::vector<ContactSheetEntry>& entries);

}  // namespace visaccess
