#pragma once
// Stage configuration structs. Each Config lists its fields once, in `fields(visitor)`:
//
//   struct Config : lidarmesh::Config<Config> {
//       double scale = 0.5;
//       template <class V> void fields(V& v) { v("scale", scale, "kernel width [m]"); }
//   };
//
// and gets from that one list `fromYaml` (rejects unknown keys and wrong types, quoting the
// key and line), `toYaml` and `operator==`. A Config may add `void validate(const ConfigNode&)
// const` for range checks.

#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config_node.hpp"

namespace lidarmesh {

// The allowed values of a string field, e.g. {"open3d", "pcl"}.
using Choices = std::vector<std::string>;

namespace config_detail {

template <class T, class = void>
struct HasFields : std::false_type {};
struct NullVisitor {
    template <class... A>
    void operator()(A&&...) {}
};
template <class T>
struct HasFields<T, std::void_t<decltype(std::declval<T&>().fields(std::declval<NullVisitor&>()))>>
    : std::true_type {};

// Scalar decoding with type checks; each throws ConfigError via node.fail().
void decode(const ConfigNode& node, bool& out);
void decode(const ConfigNode& node, int& out);
void decode(const ConfigNode& node, double& out);
void decode(const ConfigNode& node, std::string& out);
YAML::Node encode(bool v);
YAML::Node encode(int v);
YAML::Node encode(double v);
YAML::Node encode(const std::string& v);

std::string typeName(const bool*);
std::string typeName(const int*);
std::string typeName(const double*);
std::string typeName(const std::string*);

}  // namespace config_detail

// Reads the fields of a Config from a YAML map, remembering which keys it saw.
class FieldReader {
public:
    explicit FieldReader(const ConfigNode& node, std::set<std::string> ignored = {});

    template <class T>
    void operator()(const char* key, T& value, const char* /*help*/ = "") {
        seen_.insert(key);
        const ConfigNode child = node_[key];
        if (child.defined()) read(child, value);
    }
    void operator()(const char* key, std::string& value, const Choices& choices,
                    const char* help = "");

    // Throws on keys that are not fields, listing the valid ones.
    void finish() const;

private:
    template <class T>
    void read(const ConfigNode& node, T& value) {
        if constexpr (config_detail::HasFields<T>::value) {
            value = T::fromYaml(node);
        } else {
            config_detail::decode(node, value);
        }
    }
    template <class T>
    void read(const ConfigNode& node, std::vector<T>& value) {
        if (!node.yaml().IsSequence()) node.fail("expected a list");
        value.clear();
        for (std::size_t i = 0; i < node.yaml().size(); ++i) {
            const YAML::Node item = node.yaml()[i];
            const int line = item.Mark().line >= 0 ? item.Mark().line + 1 : node.line();
            T v{};
            read(ConfigNode(item, node.file(), node.path() + "[" + std::to_string(i) + "]", line),
                 v);
            value.push_back(v);
        }
    }

    ConfigNode node_;
    std::set<std::string> ignored_;
    std::set<std::string> seen_;
};

// Writes the fields of a Config into a YAML map.
class FieldWriter {
public:
    template <class T>
    void operator()(const char* key, const T& value, const char* /*help*/ = "") {
        node[key] = write(value);
    }
    void operator()(const char* key, const std::string& value, const Choices&, const char* = "") {
        node[key] = value;
    }
    YAML::Node node{YAML::NodeType::Map};

private:
    template <class T>
    YAML::Node write(const T& value) {
        if constexpr (config_detail::HasFields<T>::value) {
            return value.toYaml();
        } else {
            return config_detail::encode(value);
        }
    }
    template <class T>
    YAML::Node write(const std::vector<T>& values) {
        YAML::Node seq(YAML::NodeType::Sequence);
        for (const auto& v : values) seq.push_back(write(v));
        seq.SetStyle(YAML::EmitterStyle::Flow);
        return seq;
    }
};

// Collects the addresses of one Config's fields, then compares another against them in order.
class FieldComparer {
public:
    struct Collect {
        std::vector<const void*>* out;
        template <class T, class... Rest>
        void operator()(const char*, const T& value, Rest&&...) {
            out->push_back(&value);
        }
    };
    template <class T, class... Rest>
    void operator()(const char*, const T& value, Rest&&...) {
        const T& other = *static_cast<const T*>(others[index++]);
        if (!(value == other)) equal = false;
    }
    std::vector<const void*> others;
    std::size_t index = 0;
    bool equal = true;
};

// Describes the fields for `lidarmesh stages`: key, type, default, help.
class FieldDescriber {
public:
    struct Field {
        std::string key, type, value, help;
    };
    template <class T>
    void operator()(const char* key, const T& value, const char* help = "") {
        FieldWriter w;
        w(key, value);
        fields.push_back({key, typeOf(&value), YAML::Dump(w.node[key]), help});
    }
    void operator()(const char* key, const std::string& value, const Choices& choices,
                    const char* help = "");
    std::vector<Field> fields;

private:
    template <class T>
    static std::string typeOf(const T* p) {
        if constexpr (config_detail::HasFields<T>::value) {
            return "map";
        } else {
            return config_detail::typeName(p);
        }
    }
    template <class T>
    static std::string typeOf(const std::vector<T>*) {
        return "list of " + typeOf(static_cast<const T*>(nullptr));
    }
};

template <class Derived>
struct Config {
    // `ignored` keys are consumed by the caller (e.g. a stage's "type").
    static Derived fromYaml(const ConfigNode& node, std::set<std::string> ignored = {}) {
        Derived config;
        if (!node.defined()) return config;
        if (!node.isMap()) node.fail("expected a map of settings");
        FieldReader reader(node, std::move(ignored));
        config.fields(reader);
        reader.finish();
        config.validate(node);
        return config;
    }
    YAML::Node toYaml() const {
        FieldWriter writer;
        // fields() is written once for reading and writing; the writer does not modify.
        const_cast<Derived&>(self()).fields(writer);
        return writer.node;
    }
    bool operator==(const Derived& other) const {
        FieldComparer compare;
        FieldComparer::Collect collect{&compare.others};
        const_cast<Derived&>(other).fields(collect);
        const_cast<Derived&>(self()).fields(compare);
        return compare.equal;
    }
    bool operator!=(const Derived& other) const { return !(*this == other); }
    std::vector<FieldDescriber::Field> describe() const {
        FieldDescriber d;
        const_cast<Derived&>(self()).fields(d);
        return d.fields;
    }
    // Range checks; a Derived defines its own to reject e.g. a negative scale.
    void validate(const ConfigNode&) const {}

private:
    const Derived& self() const { return static_cast<const Derived&>(*this); }
};

// Range-check helper for validate(): fails on node[key] with "must be <what>, got <value>".
template <class T>
void require(bool ok, const ConfigNode& node, const char* key, const char* what, const T& value) {
    if (ok) return;
    YAML::Emitter e;
    e << value;
    node[key].fail(std::string("must be ") + what + ", got " + e.c_str());
}

}  // namespace lidarmesh
