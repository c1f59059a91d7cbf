#include "core/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace lidarmesh {

namespace config_detail {

namespace {
const std::string& scalarOf(const ConfigNode& node, const char* expected) {
    if (!node.yaml().IsScalar()) {
        node.fail(std::string("expected ") + expected + ", got a " +
                  (node.yaml().IsMap() ? "map" : "list"));
    }
    return node.yaml().Scalar();
}
}  // namespace

void decode(const ConfigNode& node, bool& out) {
    const std::string& s = scalarOf(node, "a boolean");
    if (s == "true" || s == "True" || s == "TRUE") {
        out = true;
    } else if (s == "false" || s == "False" || s == "FALSE") {
        out = false;
    } else {
        node.fail("expected a boolean (true or false), got '" + s + "'");
    }
}

void decode(const ConfigNode& node, int& out) {
    const std::string& s = scalarOf(node, "an integer");
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() ||
        v > std::numeric_limits<int>::max()) {
        node.fail("expected an integer, got '" + s + "'");
    }
    out = static_cast<int>(v);
}

void decode(const ConfigNode& node, double& out) {
    const std::string& s = scalarOf(node, "a number");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
        node.fail("expected a finite number, got '" + s + "'");
    }
    out = v;
}

void decode(const ConfigNode& node, std::string& out) { out = scalarOf(node, "a string"); }

YAML::Node encode(bool v) { return YAML::Node(v); }
YAML::Node encode(int v) { return YAML::Node(v); }
YAML::Node encode(double v) {
    // The shortest text that reads back to the same double (17 digits always do), so a round
    // trip is exact and the common values stay readable.
    std::string text;
    for (int p = 6; p <= std::numeric_limits<double>::max_digits10; ++p) {
        std::ostringstream t;
        t.precision(p);
        t << v;
        text = t.str();
        if (std::strtod(text.c_str(), nullptr) == v) break;
    }
    // Keep a decimal point so the value reads back as a number, not an integer.
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";
    return YAML::Node(text);
}
YAML::Node encode(const std::string& v) { return YAML::Node(v); }

std::string typeName(const bool*) { return "bool"; }
std::string typeName(const int*) { return "int"; }
std::string typeName(const double*) { return "number"; }
std::string typeName(const std::string*) { return "string"; }

}  // namespace config_detail

FieldReader::FieldReader(const ConfigNode& node, std::set<std::string> ignored)
    : node_(node), ignored_(std::move(ignored)) {}

void FieldReader::operator()(const char* key, std::string& value, const Choices& choices,
                             const char*) {
    seen_.insert(key);
    const ConfigNode child = node_[key];
    if (!child.defined()) return;
    std::string v;
    config_detail::decode(child, v);
    for (const auto& c : choices) {
        if (c == v) {
            value = v;
            return;
        }
    }
    std::string valid;
    for (const auto& c : choices) valid += (valid.empty() ? "" : ", ") + c;
    child.fail("'" + v + "' is not valid; valid values: " + valid);
}

void FieldReader::finish() const {
    for (auto it = node_.yaml().begin(); it != node_.yaml().end(); ++it) {
        const std::string key = it->first.Scalar();
        if (seen_.count(key) || ignored_.count(key)) continue;
        std::string valid;
        for (const auto& k : seen_) valid += (valid.empty() ? "" : ", ") + k;
        for (const auto& k : ignored_) valid += (valid.empty() ? "" : ", ") + k;
        const int line = it->first.Mark().line >= 0 ? it->first.Mark().line + 1 : node_.line();
        ConfigNode(it->first, node_.file(), node_.path().empty() ? key : node_.path() + "." + key,
                   line)
            .fail("unknown key; valid keys here: " + (valid.empty() ? "(none)" : valid));
    }
}

void FieldDescriber::operator()(const char* key, const std::string& value, const Choices& choices,
                                const char* help) {
    std::string type;
    for (const auto& c : choices) type += (type.empty() ? "" : "|") + c;
    fields.push_back({key, type, value, help});
}

}  // namespace lidarmesh
