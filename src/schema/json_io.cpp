#include "schema/json_io.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/input_limits.h"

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

std::string FileTypeName(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::fifo: return "a FIFO (named pipe)";
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "not a plain file";
  }
}

std::string ShowMiB(std::uintmax_t bytes) {
  return std::to_string(bytes / (1024 * 1024)) + " MiB";
}

/// The byte offset of the first NUL in `text`, or npos. nlohmann's lexer takes a NUL for the end
/// of the input (it parses C strings too), so `{valid study}\0garbage` would pass as the study.
std::size_t FirstNul(const std::string& text) { return text.find('\0'); }

void RefuseNulBytes(const std::string& text, const std::string& file) {
  const std::size_t nul = FirstNul(text);
  if (nul == std::string::npos) return;
  throw ConfigError(file, "",
                    "holds a NUL byte at " + LineColumn(text, nul) + " (byte " +
                        std::to_string(nul) + " of " + std::to_string(text.size()) +
                        "): a JSON text never contains one (a binary file, or one cut off or "
                        "padded by a failed write?)");
}

/// A study nests a few levels; millions of nested arrays (8 MB of "[[[[...") parsed into 0.75 GB
/// and seconds of work. Refused at the first level too deep, with where it is.
void RefuseDeepNesting(const std::vector<Frame>& frames, const std::string& file) {
  if (frames.size() < static_cast<std::size_t>(kMaxJsonNestingDepth)) return;
  throw ConfigError(file, PointerOf(frames, frames.size()),
                    "nested more than " + std::to_string(kMaxJsonNestingDepth) +
                        " levels deep; a study needs fewer than ten");
}

/// Refuses what is not a regular file (a FIFO would block the read forever, /dev/zero never
/// ends) and a file above `max_bytes`, before it is opened.
void CheckReadableFile(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw ConfigError(path, "", "file not found");
  }
  if (status.type() == std::filesystem::file_type::directory) {
    throw ConfigError(path, "", "is a directory; expected a JSON study file");
  }
  if (ec || status.type() != std::filesystem::file_type::regular) {
    throw ConfigError(path, "", "is not a regular file (" + FileTypeName(status.type()) +
                                    "); expected a JSON file on disk");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw ConfigError(path, "", "cannot be read: " + ec.message());
  if (size > max_bytes) {
    throw ConfigError(path, "", "is " + std::to_string(size) + " bytes, more than the limit of " +
                                    std::to_string(max_bytes) + " bytes (" + ShowMiB(max_bytes) +
                                    ") for a JSON input file");
  }
}

}  // namespace

json ParseJsonStrict(const std::string& text, const std::string& file) {
  RefuseNulBytes(text, file);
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
      case json::parse_event_t::array_start:
        RefuseDeepNesting(frames, file);
        frames.push_back(Frame{event == json::parse_event_t::object_start, "", 0, {}});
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

json ReadJsonFile(const std::string& path, std::uintmax_t max_bytes) {
  CheckReadableFile(path, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot be opened for reading");
  // In chunks, stopping one chunk past the limit: the file may have grown since it was measured.
  std::string text;
  std::vector<char> chunk(64 * 1024);
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw ConfigError(path, "", "grew past the limit of " + std::to_string(max_bytes) +
                                      " bytes (" + ShowMiB(max_bytes) + ") while it was read");
    }
  }
  return ParseJsonStrict(text, path);
}

}  // namespace tumbledock::schema
