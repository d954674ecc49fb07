#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <regex>
#include <string>

#include <anchorlab/cloud/frame_file_names.hpp>

namespace anchorlab::cloud {
namespace {

bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

std::string stemOf(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

std::optional<std::int64_t> toInt(const std::string& digits) {
  std::int64_t value = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (result.ec != std::errc() || result.ptr != digits.data() + digits.size()) {
    return std::nullopt;  // more digits than an int64 holds
  }
  return value;
}

// Days since 1970-01-01 of a proleptic Gregorian date (the usual era-based civil calendar sum).
std::int64_t daysFromCivil(std::int64_t y, std::int64_t m, std::int64_t d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;
  const std::int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

// A time split into whole seconds and a fraction, so subtracting two stamps stays exact.
struct Stamp {
  std::int64_t whole = 0;
  double fraction = 0.0;
};

std::optional<Stamp> isoStamp(const std::string& stem) {
  static const std::regex kIso(R"((\d{4})(\d{2})(\d{2})T(\d{2})(\d{2})(\d{2})(\.\d+)?)");
  std::smatch m;
  if (!std::regex_search(stem, m, kIso)) {
    return std::nullopt;
  }
  const auto field = [&m](int i) { return std::stoll(m[i].str()); };
  const std::int64_t month = field(2), day = field(3), hour = field(4), minute = field(5),
                     second = field(6);
  if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60) {
    return std::nullopt;
  }
  Stamp stamp;
  stamp.whole = daysFromCivil(field(1), month, day) * 86400 + hour * 3600 + minute * 60 + second;
  stamp.fraction = m[7].matched ? std::stod("0" + m[7].str()) : 0.0;
  return stamp;
}

std::optional<Stamp> decimalStamp(const std::string& stem) {
  static const std::regex kDecimal(R"((\d+)\.(\d+))");
  std::optional<Stamp> last;
  for (auto it = std::sregex_iterator(stem.begin(), stem.end(), kDecimal);
       it != std::sregex_iterator(); ++it) {
    const auto whole = toInt((*it)[1].str());
    if (!whole) {
      return std::nullopt;
    }
    last = Stamp{*whole, std::stod("0." + (*it)[2].str())};
  }
  return last;
}

std::optional<std::int64_t> lastNumber(const std::string& stem) {
  std::size_t end = stem.size();
  while (end > 0 && !isDigit(stem[end - 1])) {
    --end;
  }
  std::size_t begin = end;
  while (begin > 0 && isDigit(stem[begin - 1])) {
    --begin;
  }
  if (begin == end) {
    return std::nullopt;
  }
  return toInt(stem.substr(begin, end - begin));
}

bool strictlyIncreasing(const std::vector<double>& times) {
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      return false;
    }
  }
  return true;
}

template <typename Read>
std::optional<std::vector<Stamp>> readAll(const std::vector<std::string>& names, Read read) {
  std::vector<Stamp> stamps;
  for (const std::string& name : names) {
    const std::optional<Stamp> stamp = read(stemOf(name));
    if (!stamp) {
      return std::nullopt;
    }
    stamps.push_back(*stamp);
  }
  return stamps;
}

std::vector<double> relative(const std::vector<Stamp>& stamps, double seconds_per_unit) {
  std::vector<double> times;
  for (const Stamp& stamp : stamps) {
    times.push_back(static_cast<double>(stamp.whole - stamps.front().whole) * seconds_per_unit +
                    (stamp.fraction - stamps.front().fraction));
  }
  return times;
}

std::string fpsText(double fps) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", fps);
  return buffer;
}

}  // namespace

bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (isDigit(a[i]) && isDigit(b[j])) {
      // Compare the runs by value: skip leading zeros, then the longer run is larger.
      std::size_t ia = i, jb = j;
      while (ia < a.size() && a[ia] == '0')
        ++ia;
      while (jb < b.size() && b[jb] == '0')
        ++jb;
      std::size_t ea = ia, eb = jb;
      while (ea < a.size() && isDigit(a[ea]))
        ++ea;
      while (eb < b.size() && isDigit(b[eb]))
        ++eb;
      if (ea - ia != eb - jb) {
        return ea - ia < eb - jb;
      }
      const int order = a.compare(ia, ea - ia, b, jb, eb - jb);
      if (order != 0) {
        return order < 0;
      }
      if (ea - i != eb - j) {
        return ea - i < eb - j;  // equal values: fewer leading zeros first, for a total order
      }
      i = ea;
      j = eb;
      continue;
    }
    if (a[i] != b[j]) {
      return a[i] < b[j];
    }
    ++i;
    ++j;
  }
  return a.size() - i < b.size() - j;
}

FileNameTimes timesFromFileNames(const std::vector<std::string>& names, double fps) {
  FileNameTimes out;
  if (names.empty()) {
    return out;
  }
  if (const auto stamps = readAll(names, isoStamp)) {
    out.time_s = relative(*stamps, 1.0);
    if (strictlyIncreasing(out.time_s)) {
      out.rule = "date-time in the file names";
      return out;
    }
  }
  if (const auto stamps = readAll(names, decimalStamp)) {
    out.time_s = relative(*stamps, 1.0);
    if (strictlyIncreasing(out.time_s)) {
      out.rule = "seconds in the file names";
      return out;
    }
  }
  const auto integer = [](const std::string& stem) -> std::optional<Stamp> {
    const auto value = lastNumber(stem);
    return value ? std::optional<Stamp>(Stamp{*value, 0.0}) : std::nullopt;
  };
  if (const auto stamps = readAll(names, integer)) {
    const std::int64_t first = stamps->front().whole;
    struct Unit {
      std::int64_t from;
      double seconds;
      const char* rule;
    };
    const Unit kUnits[] = {{100000000000000000, 1e-9, "nanosecond stamps in the file names"},
                           {100000000000000, 1e-6, "microsecond stamps in the file names"},
                           {100000000000, 1e-3, "millisecond stamps in the file names"},
                           {1000000000, 1.0, "second stamps in the file names"}};
    std::string rule = "frame numbers in the file names at " + fpsText(fps) + " fps";
    double seconds = 1.0 / fps;
    for (const Unit& unit : kUnits) {
      if (first >= unit.from) {
        rule = unit.rule;
        seconds = unit.seconds;
        break;
      }
    }
    out.time_s = relative(*stamps, seconds);
    if (strictlyIncreasing(out.time_s)) {
      out.rule = rule;
      return out;
    }
  }
  out.time_s.clear();
  for (std::size_t i = 0; i < names.size(); ++i) {
    out.time_s.push_back(static_cast<double>(i) / fps);
  }
  out.rule = "file order at " + fpsText(fps) + " fps";
  return out;
}

}  // namespace anchorlab::cloud
