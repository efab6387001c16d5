#include "visaccess/analysis/contact_order.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace visaccess {

std::vector<std::size_t> contact_order(const std::vector<ContactSample>& samples, ContactOrder order) {
    const std::size_t n = samples.size();
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    switch (order) {
    case ContactOrder::listed:
        return idx;
    case ContactOrder::center: {
        const auto key = [n](std::size_t k) { return std::llabs(2 * static_cast<long long>(k) - static_cast<long long>(n - 1)); };
        std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
        return idx;
    }
    case ContactOrder::top: {
        // "Within a micrometre" is not transitive, so no comparator sort: repeatedly take the
        // highest remaining sample's tie group and, from it, the lowest index.
        constexpr double tie = 1e-6;
        std::vector<std::size_t> out, remaining = idx;
        while (!remaining.empty()) {
            double top = -std::numeric_limits<double>::infinity();
            for (std::size_t k : remaining) top = std::max(top, samples[k].point.z());
            auto pick = std::find_if(remaining.begin(), remaining.end(),
                                     [&](std::size_t k) { return samples[k].point.z() >= top - tie; });
            out.push_back(*pick);
            remaining.erase(pick);
        }
        return out;
    }
    }
    return idx;
}

}  // namespace visaccess
