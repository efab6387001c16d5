#pragma once
// Internal to the cloud readers (not installed): binary scalars, loaded with memcpy from a
// checked offset and byte-swapped when the file's order is not the host's. Inline: the
// binary readers call these once a value.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace visaccess::detail {

enum class Scalar : std::uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

inline std::size_t scalar_size(Scalar t) {
    switch (t) {
        case Scalar::i8:
        case Scalar::u8: return 1;
        case Scalar::i16:
        case Scalar::u16: return 2;
        case Scalar::i32:
        case Scalar::u32:
        case Scalar::f32: return 4;
        case Scalar::i64:
        case Scalar::u64:
        case Scalar::f64: return 8;
    }
    return 1;
}

inline bool is_float(Scalar t) { return t == Scalar::f32 || t == Scalar::f64; }

template <typename U>
U byte_swapped(U v) {
    if constexpr (sizeof(U) == 1) return v;
    else if constexpr (sizeof(U) == 2) return static_cast<U>(__builtin_bswap16(v));
    else if constexpr (sizeof(U) == 4) return __builtin_bswap32(v);
    else return __builtin_bswap64(v);
}

template <typename T>
T load(const unsigned char* p, bool swap) {
    using Bits = std::conditional_t<sizeof(T) == 1, std::uint8_t,
                 std::conditional_t<sizeof(T) == 2, std::uint16_t,
                 std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
    Bits bits;
    std::memcpy(&bits, p, sizeof bits);
    if (swap) bits = byte_swapped(bits);
    return std::bit_cast<T>(bits);
}

inline double load_as_double(const unsigned char* p, Scalar t, bool swap) {
    switch (t) {
        case Scalar::f32: return static_cast<double>(load<float>(p, swap));
        case Scalar::f64: return load<double>(p, swap);
        default: return 0.0;  // x, y and z are checked to be float or double
    }
}

// A list count: the PLY types are at most 32 bits wide, so int64 holds every value.
inline std::int64_t load_count(const unsigned char* p, Scalar t, bool swap) {
    switch (t) {
        case Scalar::i8: return load<std::int8_t>(p, swap);
        case Scalar::u8: return load<std::uint8_t>(p, swap);
        case Scalar::i16: return load<std::int16_t>(p, swap);
        case Scalar::u16: return load<std::uint16_t>(p, swap);
        case Scalar::i32: return load<std::int32_t>(p, swap);
        case Scalar::u32: return load<std::uint32_t>(p, swap);
        default: return -1;  // list counts are checked to be PLY integer types
    }
}

inline bool host_is_big_endian() { return std::endian::native == std::endian::big; }

}  // namespace visaccess::detail
