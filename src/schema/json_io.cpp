#include "schema/json_io.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace tumbledock::schema {
namespace {

using nlohmann::json;

std::string LineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string EscapePointerToken(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// Tracks where the parser is, to name duplicate keys by their JSON pointer.
struct Frame {
  bool is_object = false;
  std::string key;
  std::size_t index = 0;
  std::set<std::string> keys;
};

std::string PointerOf(const std::vector<Frame>& frames, std::size_t depth) {
  std::string pointer;
  for (std::size_t i = 0; i < depth && i < frames.size(); ++i) {
    pointer += '/';
    pointer += frames[i].is_object ? EscapePointerToken(frames[i].key)
                                   : std::to_string(frames[i].index);
  }
  return pointer;
}

}  // namespace

json ParseJsonStrict(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ConfigError(file, "", "the file is empty; expected a JSON object");
  }
  std::vector<Frame> frames;
  std::vector<ConfigIssue> duplicates;
  auto advance_array = [&frames]() {
    if (!frames.empty() && !frames.back().is_object) ++frames.back().index;
  };
  json::parser_callback_t callback = [&](int /*depth*/, json::parse_event_t event,
                                         json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames.push_back(Frame{true, "", 0, {}});
        break;
      case json::parse_event_t::array_start:
        frames.push_back(Frame{false, "", 0, {}});
        break;
      case json::parse_event_t::key: {
        Frame& top = frames.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          duplicates.push_back(ConfigIssue{
              file, PointerOf(frames, frames.size()),
              "duplicate key \"" + top.key + "\"; each key may appear once in an object"});
        }
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames.pop_back();
        advance_array();
        break;
      case json::parse_event_t::value:
        advance_array();
        break;
    }
    return true;
  };
  json document;
  try {
    document = json::parse(text, callback, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& error) {
    std::string what = error.what();
    // nlohmann prefixes "[json.exception.parse_error.101] parse error at line L, column C: ".
    const std::size_t colon = what.find(": ");
    const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    throw ConfigError(file, "",
                      "not valid JSON at " + LineColumn(text, error.byte > 0 ? error.byte - 1 : 0) +
                          ": " + detail +
                          " (NaN, Infinity, comments and trailing commas are not JSON)");
  } catch (const json::out_of_range& error) {
    // The parser stops inside the offending value: the frames still say where it is.
    const std::string what = error.what();
    const std::size_t quote = what.find('\'');
    const std::string literal = quote == std::string::npos ? what : what.substr(quote);
    throw ConfigError(file, PointerOf(frames, frames.size()),
                      "number " + literal + " is out of the range of a double (about ±1.8e308)");
  }
  if (!duplicates.empty()) throw ConfigError(duplicates);
  return document;
}

json ReadJsonFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw ConfigError(path, "", "file not found");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path, "", "is a directory; expected a JSON study file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot be opened for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseJsonStrict(buffer.str(), path);
}

}  // namespace tumbledock::schema
