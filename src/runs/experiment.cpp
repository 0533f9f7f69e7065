#include "runs/experiment.h"

#include <toml++/toml.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/files.h"
#include "core/limits.h"
#include "runs/detail/config_reader.h"

namespace adam::runs {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxName = 80;  // characters of an experiment's or a variant's name

// a TOML basic string: quoted, with backslash, quote and control characters escaped
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += code;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

bool folder_safe(const std::string& name) {
  if (name.empty() || name.size() > kMaxName || name[0] == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

class ExperimentReader {
 public:
  ExperimentReader(const std::string& file, const std::string& base_dir)
      : m_file(file), m_base_dir(base_dir), m_reader(file) {}

  core::Result<Experiment> read(const toml::table& root) {
    Experiment e;
    e.name = folder_name(fs::path(m_file).stem().string());
    if (e.name.empty()) e.name = "experiment";
    bool has_seeds = false;
    for (const auto& [k, node] : root) {
      const std::string key(k.str());
      if (key == "name") name(node, e);
      else if (key == "seeds") has_seeds = seeds(node, e);
      else if (key == "base") base(node, e);
      else if (key != "variant")
        m_reader.error(node, "unknown key '" + key + "' (known: name, seeds, base, [[variant]])");
    }
    if (!has_seeds && m_reader.diagnostics().empty())
      m_reader.diagnostics().push_back(core::error_at(m_file, 0, 0, "no 'seeds': give a count (seeds = 10) or a list"));
    if (!m_reader.diagnostics().empty()) return m_reader.diagnostics();

    const toml::node* variants = root.get("variant");
    const toml::array* list = variants ? variants->as_array() : nullptr;
    if (variants && (!list || !list->is_array_of_tables()))
      m_reader.error(*variants, "'variant' must be an array of tables ([[variant]])");
    else if (!list || list->empty())
      m_reader.diagnostics().push_back(
          core::error_at(m_file, 0, 0, "no [[variant]]: an experiment has at least one, each a name and the keys it sets"));
    else if (list->size() > kMaxVariants)
      m_reader.error(*list, std::to_string(list->size()) + " variants, more than " + std::to_string(kMaxVariants));
    else
      for (const auto& v : *list) variant(*v.as_table(), e);
    if (!m_reader.diagnostics().empty()) return m_reader.diagnostics();
    return e;
  }

 private:
  void name(const toml::node& node, Experiment& e) {
    const auto text = node.value<std::string>();
    if (!text || !folder_safe(*text))
      m_reader.error(node, "name: expected a folder name of letters, digits, '-', '_' and '.' (at most " +
                               std::to_string(kMaxName) + ", not starting with '.'), found " +
                               (text ? "'" + *text + "'" : detail::describe(node)));
    else e.name = *text;
  }

  bool seeds(const toml::node& node, Experiment& e) {
    if (node.is_integer()) {
      const auto n = *node.value<std::int64_t>();
      if (n < 1 || n > static_cast<std::int64_t>(kMaxSeeds)) {
        m_reader.error(node, "seeds: value " + std::to_string(n) + " outside [1, " + std::to_string(kMaxSeeds) + "]");
        return true;
      }
      for (std::int64_t s = 1; s <= n; ++s) e.seeds.push_back(static_cast<std::uint64_t>(s));
      return true;
    }
    const toml::array* list = node.as_array();
    if (!list || list->empty() || list->size() > kMaxSeeds) {
      m_reader.error(node, "seeds: expected a count in [1, " + std::to_string(kMaxSeeds) +
                               "] or a list of 1 to " + std::to_string(kMaxSeeds) + " seeds, found " +
                               (list ? std::to_string(list->size()) + " seeds" : detail::describe(node)));
      return true;
    }
    std::set<std::uint64_t> seen;
    for (const auto& s : *list) {
      const auto v = s.value<std::int64_t>();
      if (!s.is_integer() || !v || *v < 0) {
        m_reader.error(s, "seeds: expected a whole number in [0, 9.2e+18], found " + detail::describe(s));
        continue;
      }
      if (!seen.insert(static_cast<std::uint64_t>(*v)).second) {
        m_reader.error(s, "seeds: seed " + std::to_string(*v) + " is listed twice");
        continue;
      }
      e.seeds.push_back(static_cast<std::uint64_t>(*v));
    }
    return true;
  }

  void base(const toml::node& node, Experiment& e) {
    if (const auto path = node.value<std::string>()) {
      const fs::path full = fs::path(*path).is_absolute() ? fs::path(*path) : fs::path(m_base_dir) / *path;
      auto config = load_config(full.lexically_normal().string());
      if (!config) {
        for (const auto& d : config.diagnostics()) m_reader.diagnostics().push_back(d);
        m_reader.error(node, "base: the config file '" + *path + "' cannot be used (see above)");
        return;
      }
      e.base = *config;
      return;
    }
    const toml::table* table = node.as_table();
    if (!table) {
      m_reader.error(node, "base: expected a config file's name or a [base] table, found " + detail::describe(node));
      return;
    }
    detail::ConfigReader reader(m_file);
    reader.read(*table, e.base, {}, false);
    reader.check(e.base);
    for (const auto& d : reader.diagnostics()) m_reader.diagnostics().push_back(d);
  }

  void variant(const toml::table& table, Experiment& e) {
    Variant v;
    const toml::node* name = table.get("name");
    const auto text = name ? name->value<std::string>() : std::nullopt;
    if (!text || text->empty() || text->size() > kMaxName) {
      if (name) m_reader.error(*name, "variant name: expected 1 to " + std::to_string(kMaxName) + " characters, found " +
                                          (text ? std::to_string(text->size()) : detail::describe(*name)));
      else m_reader.error(table, "a [[variant]] without a name");
      return;
    }
    v.name = *text;
    v.folder = folder_name(v.name);
    for (const auto& other : e.variants) {
      if (other.name == v.name) return m_reader.error(*name, "variant '" + v.name + "' is named twice");
      if (other.folder == v.folder)
        return m_reader.error(*name, "variants '" + other.name + "' and '" + v.name + "' would share the folder '" +
                                         v.folder + "': name them apart by a letter or digit");
    }
    if (v.folder.empty()) return m_reader.error(*name, "variant name '" + v.name + "' has no letter or digit to name its folder");

    // the variant's keys on top of the base, checked as one config
    v.config = e.base;
    detail::ConfigReader reader(m_file);
    reader.read(table, v.config, {"name"}, false);
    reader.check(v.config);
    if (const toml::node* workers = table.at_path("evolution.workers").node())
      reader.error(*workers, "evolution.workers: the runs of an experiment share their workers; set them in the base or with --workers");
    for (auto d : reader.diagnostics()) {
      d.message = "variant '" + v.name + "': " + d.message;
      m_reader.diagnostics().push_back(std::move(d));
    }
    v.keys = reader.keys();
    e.variants.push_back(std::move(v));
  }

  const std::string& m_file;
  std::string m_base_dir;
  detail::ConfigReader m_reader;  ///< holds the diagnostics of the whole file
};

}  // namespace

std::string folder_name(std::string_view name) {
  std::string out;
  bool gap = false;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80 && std::isalnum(u)) {
      if (gap && !out.empty()) out += '-';
      out += static_cast<char>(std::tolower(u));
      gap = false;
    } else {
      gap = true;
    }
  }
  return out;
}

core::Result<Experiment> parse_experiment(std::string_view text, const std::string& file, const std::string& base_dir) {
  toml::table table;
  try {
    table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source().begin;
    return core::error_at(file, static_cast<int>(src.line), static_cast<int>(src.column), std::string(e.description()));
  }
  return ExperimentReader(file, base_dir).read(table);
}

core::Result<Experiment> load_experiment(const std::string& path) {
  const auto text = core::read_text_file(path, core::kMaxConfigBytes);
  if (!text) return text.diagnostics();
  const std::string dir = fs::path(path).parent_path().string();
  return parse_experiment(*text, path, dir.empty() ? "." : dir);
}

std::string write_experiment(const Experiment& e) {
  std::ostringstream out;
  out << "# The experiment as run: the base config with every key written out, each variant's\n"
      << "# keys, the seeds. Every run of it is runs/<variant>/seed-<seed>/.\n"
      << "name = \"" << e.name << "\"\n"
      << "seeds = [";
  for (std::size_t i = 0; i < e.seeds.size(); ++i) out << (i ? ", " : "") << e.seeds[i];
  out << "]\n";
  // the base as config.toml writes it, its tables moved under [base], the seed left out
  std::istringstream config(write_config(e.base));
  for (std::string line; std::getline(config, line);) {
    if (line.rfind("seed = ", 0) == 0) continue;
    if (line.rfind("[", 0) == 0) line = "[base." + line.substr(1);
    out << line << "\n";
  }
  for (const auto& v : e.variants) {
    out << "\n[[variant]]\nname = " << toml_string(v.name) << "\n";
    const auto values = config_values(v.config);
    for (const auto& key : v.keys)
      for (const auto& value : values)
        if (value.key == key) out << key << " = " << toml_number(value.value, value.integer) << "\n";
  }
  return out.str();
}

RunConfig run_config(const Variant& variant, std::uint64_t seed) {
  RunConfig c = variant.config;
  c.seed = seed;
  return c;
}

}  // namespace adam::runs
