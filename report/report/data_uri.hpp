#pragma once
// data: URIs (RFC 2397) with base64 content (RFC 4648 section 4), for a report.html that carries
// its figures inside it and so makes no request of its own.
#include <string>
#include <string_view>

namespace rotor::report {

// The base64 alphabet of RFC 4648 section 4 with '=' padding, no line breaks.
std::string base64(std::string_view bytes);

// "data:<media_type>;base64,<base64(bytes)>". `media_type` is written as it is (e.g.
// "image/svg+xml"); every character of the result is safe in a quoted HTML attribute.
std::string data_uri(std::string_view media_type, std::string_view bytes);

}  // namespace rotor::report
