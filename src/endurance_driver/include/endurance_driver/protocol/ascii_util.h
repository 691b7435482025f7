// Small helpers shared by the ASCII protocol parsers: locale-free number parsing, field
// splitting, NMEA 0183 checksums and civil-time conversion.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace endurance_driver {
namespace protocol {

/// Parses the whole of `s` (no leading/trailing blanks) as a decimal floating point number.
/// Locale independent; rejects "nan"/"inf" so a corrupted line can't inject them.
std::optional<double> parseDouble(std::string_view s);

/// Parses the whole of `s` as a signed decimal integer.
std::optional<std::int64_t> parseInt(std::string_view s);

/// Parses the whole of `s` as an unsigned integer in `base` (10 or 16).
std::optional<std::uint64_t> parseUnsigned(std::string_view s, int base);

/// Splits on `delim`, keeping empty fields (NMEA semantics).
std::vector<std::string_view> splitFields(std::string_view s, char delim);

/// Splits on runs of blanks (space/tab), dropping empty fields.
std::vector<std::string_view> splitWhitespace(std::string_view s);

/// Removes leading and trailing spaces and tabs.
std::string_view trim(std::string_view s);

/// XOR of every byte of `body` (the characters between '$' and '*', NMEA 0183 sec. 5.3).
std::uint8_t nmeaChecksum(std::string_view body);

/// Two upper-case hex digits.
std::string hexByte(std::uint8_t value);

/// True when every byte is printable ASCII or a tab.
bool isPrintableAscii(std::string_view s);

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t daysFromCivil(std::int64_t year, unsigned month, unsigned day);

/// Seconds since the Unix epoch (UTC) of a civil date/time; no validation.
double unixTime(int year, int month, int day, int hour, int minute, double second);

/// Inverse of unixTime for whole days: fills year/month/day.
void civilFromDays(std::int64_t days, int* year, int* month, int* day);

}  // namespace protocol
}  // namespace endurance_driver
