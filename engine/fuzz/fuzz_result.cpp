// libFuzzer target: the result reader (`visaccess diff`, `check --result` read any file a
// user names). Besides "bad input is an input error", it checks the reader against the
// writer: a document the reader accepts is written, read and written again to the same text
// (the first write may round a value to the nanometre; after it nothing may move), and it
// differs from itself in nothing. Seeds: golden/ (every bundled scene's result).
#include "visaccess/analysis/result_json.hpp"
#include "visaccess/compare/tolerance.hpp"
#include "visaccess/compare/result_diff.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace visaccess;
    const fuzz::fs::path file = fuzz::workspace().root() / "fuzz_result.json";
    fuzz::write_file(file, fuzz::bytes(data, size));
    fuzz::expect_only_input_errors([&] {
        const AnalysisResult read = read_result_file(file.string());
        const std::string written = Json(read).dump(2);
        const AnalysisResult reread = Json::parse(written).get<AnalysisResult>();
        if (Json(reread).dump(2) != written) {
            std::fprintf(stderr, "fuzz finding: a result read, written and read again is written differently\n");
            std::abort();
        }
        if (!diff_results(read, reread, exact_counts, exact_bisection).empty()) {
            std::fprintf(stderr, "fuzz finding: a result read back differs from the one written\n");
            std::abort();
        }
    });
    return 0;
}
