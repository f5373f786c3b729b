// Validation of plant_input.json: every key is checked for presence, type and range, and
// unknown keys are rejected. Messages: "FILE: key.path: expected ..., got VALUE".
// This file reads the document (bounds, syntax) and its top level; each section has its own
// reader and file (input_reader.hpp).
#include "odosil/plant/io/input.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "input_limits.hpp"
#include "input_reader.hpp"

namespace odosil::plant {

using input_detail::json;
using input_detail::Reader;

namespace {

// "byte 1234 (line 5, column 7)" of an offset into the text (0-based byte offset; line and
// column 1-based, the column in bytes).
std::string place(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return "byte " + std::to_string(offset) + " (line " + std::to_string(line) + ", column " +
         std::to_string(col) + ")";
}

// `text` with every byte that is not printable ASCII as \xNN (nlohmann's "last read" shows
// the bytes read as they are: a message stays one line of ASCII).
std::string printable(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xF];
    }
  }
  return out;
}

// The first offset at which arrays and objects are nested deeper than kMaxInputDepth, or
// npos. Brackets inside strings do not count. (nlohmann's parser is iterative, but its
// serializer is not: an array nested 200 000 deep, printed in the refusal's message,
// overflowed the stack.)
std::size_t too_deep_at(const std::string& text) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxInputDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

// nlohmann's DOM builder, which also keeps the key path of the value being read, so that
// a parse error (a syntax error, or a number beyond a double such as 1e999, which
// nlohmann's json::parse throws as an out_of_range without a place) names where it is.
class PlacedSax : public nlohmann::detail::json_sax_dom_parser<json> {
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  struct Frame {
    bool array;
    std::string key;        // object: the key whose value is being read ("" between)
    std::size_t items = 0;  // array: values begun so far
  };

 public:
  explicit PlacedSax(json& root) : Base(root, false) {}

  bool null() { begin(); return done(Base::null()); }
  bool boolean(bool v) { begin(); return done(Base::boolean(v)); }
  bool number_integer(number_integer_t v) { begin(); return done(Base::number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) { begin(); return done(Base::number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) { begin(); return done(Base::number_float(v, s)); }
  bool string(string_t& v) { begin(); return done(Base::string(v)); }
  bool binary(binary_t& v) { begin(); return done(Base::binary(v)); }
  bool start_object(std::size_t n) {
    begin();
    frames_.push_back({false, "", 0});
    return Base::start_object(n);
  }
  bool key(string_t& k) {
    frames_.back().key = k;
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return done(Base::end_object());
  }
  bool start_array(std::size_t n) {
    begin();
    frames_.push_back({true, "", 0});
    return Base::start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    return done(Base::end_array());
  }
  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& ex) {
    error_ = true;
    position_ = position;
    what_ = ex.what();
    return false;
  }

  bool failed() const { return error_; }
  /// nlohmann's position is the count of bytes read, the offending one included.
  std::size_t offset() const { return position_ == 0 ? 0 : position_ - 1; }
  const std::string& what() const { return what_; }
  /// Key path of the value being read when the error came ("" at the top).
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == frames_.size();
      if (f.array) {
        // the value being read: a container begun (not last), or the next item
        const std::size_t index = last ? f.items : (f.items == 0 ? 0 : f.items - 1);
        p += "[" + std::to_string(index) + "]";
      } else if (!f.key.empty() || !last) {
        const std::string k = Reader::shown_key(f.key);
        p += p.empty() ? k : "." + k;
      }
    }
    return p;
  }

 private:
  void begin() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().items;
  }
  // a value read whole: its object's key no longer names what is being read
  bool done(bool ok) {
    if (!frames_.empty() && !frames_.back().array) frames_.back().key.clear();
    return ok;
  }
  std::vector<Frame> frames_;
  bool error_ = false;
  std::size_t position_ = 0;
  std::string what_;
};

// The document: at most kMaxInputBytes and kMaxInputDepth, valid JSON, every number a
// finite double; else an InputError "FILE: byte N (line L, column C)[, key PATH]: ...".
json parse_document(const std::string& text, const std::string& file) {
  if (text.size() > kMaxInputBytes)
    throw InputError(file + ": " + place(text, kMaxInputBytes) + ": expected a plant input of at most " +
                     std::to_string(kMaxInputBytes) + " bytes, got " + std::to_string(text.size()));
  const std::size_t deep = too_deep_at(text);
  if (deep != std::string::npos)
    throw InputError(file + ": " + place(text, deep) + ": expected arrays and objects nested at most " +
                     std::to_string(kMaxInputDepth) + " deep, got deeper");
  json doc;
  PlacedSax sax(doc);
  const bool ok = json::sax_parse(text, &sax);
  if (!ok || sax.failed()) {
    const std::string key = sax.path();
    std::string what = sax.what();
    const std::size_t brk = what.find("] ");  // "[json.exception.parse_error.101] ..."
    if (what.rfind("[json.exception.", 0) == 0 && brk != std::string::npos) what = what.substr(brk + 2);
    const std::size_t at = what.find(": ");  // "parse error at line 1, column 2: ..." (given above)
    if (what.rfind("parse error at line ", 0) == 0 && at != std::string::npos) what = what.substr(at + 2);
    what = printable(what);
    if (what.size() > Reader::kShownMax)  // "last read: '<a whole long string>'"
      what = what.substr(0, Reader::kShownMax - 40) + "... (" + std::to_string(what.size()) + " characters)";
    throw InputError(file + ": " + place(text, sax.offset()) + (key.empty() ? "" : ", key " + key) +
                     ": expected valid JSON with finite numbers, got " + what);
  }
  return doc;
}

}  // namespace

PlantInput parse_plant_input_text(const std::string& text, const std::string& file_label) {
  const json doc = parse_document(text, file_label);
  const Reader r(file_label);
  r.object(doc, "", {"scenario", "seed", "cycle_s", "max_duration_s", "vehicle", "train", "track",
                     "driver", "sensors", "switches"});
  PlantInput in;
  in.scenario = r.string(doc, "", "scenario");
  in.seed = r.integer(doc, "", "seed", std::numeric_limits<std::int64_t>::min(),
                      std::numeric_limits<std::int64_t>::max());
  in.cycle_s = r.number(doc, "", "cycle_s", input_detail::kCycleMinS, input_detail::kCycleMaxS);
  in.max_duration_s = r.number(doc, "", "max_duration_s", 0.0, 1e7, true);
  input_detail::read_vehicle(r, doc, in);
  input_detail::read_train(r, doc, in);
  input_detail::read_track(r, doc, in);
  input_detail::read_driver(r, doc, in);
  input_detail::read_sensors(r, doc, in);

  // switches
  const json& sw = r.sub(doc, "", "switches", {"wsp", "anti_slip", "end_at_max_duration"});
  in.wsp_enabled = r.boolean(sw, "switches", "wsp");
  in.anti_slip_enabled = r.boolean(sw, "switches", "anti_slip");
  if (sw.contains("end_at_max_duration")) in.end_at_max_duration = r.boolean(sw, "switches", "end_at_max_duration");
  return in;
}

PlantInput parse_plant_input_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path + ": cannot be opened: " + std::strerror(errno));
  // Read at most kMaxInputBytes + 1 bytes: /dev/zero, /dev/urandom or a pipe that never
  // ends is refused once it is larger than any plant input may be.
  std::string text;
  std::vector<char> buf(1 << 16);
  for (;;) {
    const std::size_t want = std::min(buf.size(), kMaxInputBytes + 1 - text.size());
    const std::size_t n = std::fread(buf.data(), 1, want, f);
    text.append(buf.data(), n);
    if (text.size() > kMaxInputBytes) {
      std::fclose(f);
      throw InputError(path + ": byte " + std::to_string(kMaxInputBytes) + ": expected a plant input of at most " +
                       std::to_string(kMaxInputBytes) + " bytes, got more");
    }
    if (n < want) {
      const int err = errno;
      const bool failed = std::ferror(f) != 0;
      std::fclose(f);
      if (failed)
        throw InputError(path + ": byte " + std::to_string(text.size()) + ": cannot be read: " + std::strerror(err));
      break;
    }
  }
  return parse_plant_input_text(text, path);
}

}  // namespace odosil::plant
