// key=value files shared by conf_runner (meta.txt), conf_check (result.txt) and conf_report.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

namespace conf {

struct KV {
    std::map<std::string, std::string> m;
    bool loaded = false;

    static KV load(const std::string &path) {
        KV kv;
        std::ifstream in(path);
        if (!in) return kv;
        kv.loaded = true;
        std::string line;
        while (std::getline(in, line)) {
            size_t eq = line.find('=');
            if (eq == std::string::npos) continue;
            kv.m[line.substr(0, eq)] = line.substr(eq + 1);
        }
        return kv;
    }
    bool has(const std::string &k) const { return m.count(k) != 0; }
    std::string get(const std::string &k, const std::string &def = "") const {
        auto it = m.find(k);
        return it == m.end() ? def : it->second;
    }
    double num(const std::string &k, double def = 0.0) const {
        auto it = m.find(k);
        if (it == m.end() || it->second.empty()) return def;
        char *end = nullptr;
        double v = std::strtod(it->second.c_str(), &end);
        return end == it->second.c_str() ? def : v;
    }
    long long integer(const std::string &k, long long def = 0) const {
        auto it = m.find(k);
        if (it == m.end() || it->second.empty()) return def;
        return std::strtoll(it->second.c_str(), nullptr, 0);
    }
    void set(const std::string &k, const std::string &v) {
        std::string c = v;
        for (char &ch : c)
            if (ch == '\n' || ch == '\r') ch = ' ';
        m[k] = c;
    }
    void set(const std::string &k, long long v) { m[k] = std::to_string(v); }
    void setf(const std::string &k, double v, const char *fmt = "%.4f") {
        char b[64];
        std::snprintf(b, sizeof b, fmt, v);
        m[k] = b;
    }
    bool save(const std::string &path) const {
        std::string tmp = path + ".tmp";
        FILE *f = std::fopen(tmp.c_str(), "w");
        if (!f) return false;
        for (auto &[k, v] : m) std::fprintf(f, "%s=%s\n", k.c_str(), v.c_str());
        if (std::fclose(f) != 0) return false;
        return std::rename(tmp.c_str(), path.c_str()) == 0;
    }
};

}  // namespace conf
