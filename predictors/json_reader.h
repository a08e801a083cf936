#ifndef MPTEB_PREDICTORS_JSON_READER_H_
#define MPTEB_PREDICTORS_JSON_READER_H_

#include <string>
#include <utility>
#include <vector>

namespace mpteb {

// A small JSON document model for the predictor files (model weights, test
// fixtures).  yaml-cpp reads JSON too, but takes about 0.2 s per megabyte and
// cannot say which key a truncated file stopped in; this reader is about ten
// times faster and every error names the file and the key path being read.
//
// Arrays whose elements are all numbers are stored flat as doubles (the
// weight files are mostly such arrays); other arrays keep their elements.
class JsonValue {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  JsonValue() = default;

  Type type() const { return type_; }
  bool IsNull() const { return type_ == Type::kNull; }
  bool IsNumber() const { return type_ == Type::kNumber; }
  bool IsString() const { return type_ == Type::kString; }
  bool IsBool() const { return type_ == Type::kBool; }
  bool IsArray() const { return type_ == Type::kArray; }
  bool IsObject() const { return type_ == Type::kObject; }
  // An array all of whose elements are numbers (an empty array is one too).
  bool IsNumberArray() const { return type_ == Type::kArray && items_.empty(); }

  double number() const { return number_; }
  bool boolean() const { return number_ != 0.0; }
  const std::string& string() const { return string_; }
  // Elements of a number array.
  const std::vector<double>& numbers() const { return numbers_; }
  // Elements of any other array.
  const std::vector<JsonValue>& items() const { return items_; }
  // Number of elements of an array of either kind.
  size_t size() const {
    return IsNumberArray() ? numbers_.size() : items_.size();
  }
  const std::vector<std::pair<std::string, JsonValue>>& members() const {
    return members_;
  }
  // The member called `key` of an object, or nullptr.
  const JsonValue* Find(const std::string& key) const;

  static const char* TypeName(Type type);

 private:
  friend class JsonParser;

  Type type_ = Type::kNull;
  double number_ = 0.0;
  std::string string_;
  std::vector<double> numbers_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

// Parses `text`.  Errors throw InputError "<source>: JSON error at byte N
// (in key 'a.b.c'): <what>".
JsonValue ParseJson(const std::string& text, const std::string& source);

// Reads and parses a file; a missing file is an InputError too.
JsonValue LoadJsonFile(const std::string& path);

// Reads nested number arrays of any depth into a flat row-major vector and
// their shape; throws InputError naming `source` and `key` when the arrays
// are ragged or hold something other than numbers.
void FlattenJsonNumbers(const JsonValue& value, const std::string& source,
                        const std::string& key, std::vector<int>* shape,
                        std::vector<double>* data);

// Appends `value` to `out` as a JSON string literal.
void AppendJsonString(const std::string& value, std::string* out);

}  // namespace mpteb

#endif  // MPTEB_PREDICTORS_JSON_READER_H_
