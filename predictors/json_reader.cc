#include "predictors/json_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "framework/input_error.h"

namespace mpteb {

// Recursive-descent parser that keeps the key path it is in, so that a
// truncated or malformed file can be reported as "in key 'tensors.x.data'".
class JsonParser {
 public:
  JsonParser(const std::string& text, const std::string& source)
      : text_(text), source_(source) {}

  JsonValue ParseDocument() {
    JsonValue value;
    SkipSpace();
    ParseValue(&value);
    SkipSpace();
    if (pos_ != text_.size()) Fail("unexpected text after the document");
    return value;
  }

 private:
  static constexpr int kMaxDepth = 64;

  [[noreturn]] void Fail(const std::string& what) const {
    std::string key;
    for (const std::string& part : path_) {
      if (!key.empty() && part[0] != '[') key += ".";
      key += part;
    }
    std::ostringstream out;
    out << source_ << ": JSON error at byte " << pos_;
    if (!key.empty()) out << " (in key '" << key << "')";
    out << ": " << what;
    throw InputError(out.str());
  }

  void SkipSpace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\n' && c != '\r' && c != '\t') break;
      ++pos_;
    }
  }

  char Peek() {
    if (pos_ >= text_.size()) Fail("unexpected end of file (truncated?)");
    return text_[pos_];
  }

  void Expect(char c) {
    if (Peek() != c) Fail(std::string("expected '") + c + "'");
    ++pos_;
  }

  void ExpectWord(const char* word) {
    for (const char* p = word; *p != '\0'; ++p) {
      if (Peek() != *p) Fail(std::string("expected '") + word + "'");
      ++pos_;
    }
  }

  void ParseValue(JsonValue* value) {
    if (static_cast<int>(path_.size()) > kMaxDepth) Fail("nested too deeply");
    const char c = Peek();
    switch (c) {
      case '{':
        ParseObject(value);
        return;
      case '[':
        ParseArray(value);
        return;
      case '"':
        value->type_ = JsonValue::Type::kString;
        ParseString(&value->string_);
        return;
      case 't':
        ExpectWord("true");
        value->type_ = JsonValue::Type::kBool;
        value->number_ = 1.0;
        return;
      case 'f':
        ExpectWord("false");
        value->type_ = JsonValue::Type::kBool;
        value->number_ = 0.0;
        return;
      case 'n':
        ExpectWord("null");
        value->type_ = JsonValue::Type::kNull;
        return;
      default:
        value->type_ = JsonValue::Type::kNumber;
        value->number_ = ParseNumber();
        return;
    }
  }

  double ParseNumber() {
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    // JSON has no NaN or Infinity; tolerate Python's spelling of them only to
    // report them clearly.
    if (*begin == 'N' || *begin == 'I' ||
        (*begin == '-' && begin + 1 < end && begin[1] == 'I')) {
      Fail("NaN or Infinity is not a valid number");
    }
    const char* start = begin;
    if (*start == '+') Fail("expected a value");
    double value = 0.0;
    const auto result = std::from_chars(start, end, value);
    if (result.ec == std::errc::result_out_of_range) {
      Fail("number out of range");
    }
    if (result.ec != std::errc() || result.ptr == start) {
      // A number cut by the end of the file ("-", "1e") is a truncation.
      bool only_number_chars = true;
      for (const char* p = begin; p < end; ++p) {
        if (std::string("+-.eE0123456789").find(*p) == std::string::npos) {
          only_number_chars = false;
          break;
        }
      }
      Fail(only_number_chars ? "unexpected end of file (truncated?)"
                             : "expected a value");
    }
    pos_ += static_cast<size_t>(result.ptr - begin);
    return value;
  }

  void ParseString(std::string* out) {
    Expect('"');
    out->clear();
    while (true) {
      const char c = Peek();
      ++pos_;
      if (c == '"') return;
      if (c != '\\') {
        out->push_back(c);
        continue;
      }
      const char e = Peek();
      ++pos_;
      switch (e) {
        case '"':
          out->push_back('"');
          break;
        case '\\':
          out->push_back('\\');
          break;
        case '/':
          out->push_back('/');
          break;
        case 'b':
          out->push_back('\b');
          break;
        case 'f':
          out->push_back('\f');
          break;
        case 'n':
          out->push_back('\n');
          break;
        case 'r':
          out->push_back('\r');
          break;
        case 't':
          out->push_back('\t');
          break;
        case 'u': {
          if (pos_ + 4 > text_.size()) Fail("unexpected end of file");
          unsigned code = 0;
          const char* hex = text_.data() + pos_;
          const auto result = std::from_chars(hex, hex + 4, code, 16);
          if (result.ec != std::errc() || result.ptr != hex + 4) {
            Fail("bad \\u escape in string");
          }
          pos_ += 4;
          // Names in these files are ASCII; anything else is kept as UTF-8
          // of the basic plane (surrogate pairs are not combined).
          if (code < 0x80) {
            out->push_back(static_cast<char>(code));
          } else if (code < 0x800) {
            out->push_back(static_cast<char>(0xC0 | (code >> 6)));
            out->push_back(static_cast<char>(0x80 | (code & 0x3F)));
          } else {
            out->push_back(static_cast<char>(0xE0 | (code >> 12)));
            out->push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
            out->push_back(static_cast<char>(0x80 | (code & 0x3F)));
          }
          break;
        }
        default:
          Fail("bad escape in string");
      }
    }
  }

  void ParseArray(JsonValue* value) {
    Expect('[');
    value->type_ = JsonValue::Type::kArray;
    SkipSpace();
    if (Peek() == ']') {
      ++pos_;
      return;
    }
    // Stays a flat number array until a non-number element shows up.
    bool all_numbers = true;
    for (size_t index = 0;; ++index) {
      SkipSpace();
      path_.push_back("[" + std::to_string(index) + "]");
      const char c = Peek();
      const bool is_number = c == '-' || (c >= '0' && c <= '9');
      if (all_numbers && is_number) {
        value->numbers_.push_back(ParseNumber());
      } else {
        if (all_numbers) {
          all_numbers = false;
          for (double x : value->numbers_) {
            JsonValue item;
            item.type_ = JsonValue::Type::kNumber;
            item.number_ = x;
            value->items_.push_back(std::move(item));
          }
          value->numbers_.clear();
        }
        value->items_.emplace_back();
        ParseValue(&value->items_.back());
      }
      path_.pop_back();
      SkipSpace();
      const char next = Peek();
      ++pos_;
      if (next == ']') return;
      if (next != ',') {
        --pos_;
        Fail("expected ',' or ']' in array");
      }
    }
  }

  void ParseObject(JsonValue* value) {
    Expect('{');
    value->type_ = JsonValue::Type::kObject;
    SkipSpace();
    if (Peek() == '}') {
      ++pos_;
      return;
    }
    while (true) {
      SkipSpace();
      std::string key;
      ParseString(&key);
      SkipSpace();
      Expect(':');
      SkipSpace();
      path_.push_back(key);
      value->members_.emplace_back(key, JsonValue());
      ParseValue(&value->members_.back().second);
      path_.pop_back();
      SkipSpace();
      const char next = Peek();
      ++pos_;
      if (next == '}') return;
      if (next != ',') {
        --pos_;
        Fail("expected ',' or '}' in object");
      }
    }
  }

  const std::string& text_;
  const std::string& source_;
  size_t pos_ = 0;
  std::vector<std::string> path_;
};

const JsonValue* JsonValue::Find(const std::string& key) const {
  for (const auto& [name, value] : members_) {
    if (name == key) return &value;
  }
  return nullptr;
}

const char* JsonValue::TypeName(Type type) {
  switch (type) {
    case Type::kNull:
      return "null";
    case Type::kBool:
      return "a boolean";
    case Type::kNumber:
      return "a number";
    case Type::kString:
      return "a string";
    case Type::kArray:
      return "an array";
    case Type::kObject:
      return "an object";
  }
  return "?";
}

JsonValue ParseJson(const std::string& text, const std::string& source) {
  JsonParser parser(text, source);
  return parser.ParseDocument();
}

JsonValue LoadJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseJson(buffer.str(), path);
}

namespace {

void Flatten(const JsonValue& value, const std::string& source,
             const std::string& key, int depth, std::vector<int>* shape,
             std::vector<double>* data) {
  if (!value.IsArray()) {
    throw InputError(source + ": key '" + key + "': expected an array, got " +
                     JsonValue::TypeName(value.type()));
  }
  const int size = static_cast<int>(value.size());
  if (static_cast<int>(shape->size()) == depth) {
    shape->push_back(size);
  } else if ((*shape)[depth] != size) {
    throw InputError(source + ": key '" + key +
                     "': ragged array (rows of different lengths)");
  }
  if (value.IsNumberArray()) {
    if (static_cast<int>(shape->size()) != depth + 1 && size > 0) {
      throw InputError(source + ": key '" + key +
                       "': ragged array (numbers where arrays were expected)");
    }
    data->insert(data->end(), value.numbers().begin(), value.numbers().end());
    return;
  }
  for (const JsonValue& item : value.items()) {
    Flatten(item, source, key, depth + 1, shape, data);
  }
}

}  // namespace

void FlattenJsonNumbers(const JsonValue& value, const std::string& source,
                        const std::string& key, std::vector<int>* shape,
                        std::vector<double>* data) {
  shape->clear();
  data->clear();
  Flatten(value, source, key, 0, shape, data);
  size_t count = 1;
  for (int n : *shape) count *= static_cast<size_t>(n);
  if (count != data->size()) {
    throw InputError(source + ": key '" + key + "': ragged array");
  }
}

void AppendJsonString(const std::string& value, std::string* out) {
  out->push_back('"');
  for (char c : value) {
    switch (c) {
      case '"':
        *out += "\\\"";
        break;
      case '\\':
        *out += "\\\\";
        break;
      case '\n':
        *out += "\\n";
        break;
      case '\t':
        *out += "\\t";
        break;
      case '\r':
        *out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          *out += buffer;
        } else {
          out->push_back(c);
        }
    }
  }
  out->push_back('"');
}

}  // namespace mpteb
