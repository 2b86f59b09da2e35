#include <fstream>
#include <sstream>

#include "args.hpp"
#include "commands/command.hpp"
#include "errors.hpp"
#include "output.hpp"

namespace scree::client {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw CliError(exit_other, "cannot write '" + path + "'");
}

std::string job_id_arg(const std::string& text) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos ||
      text.find_first_not_of('0') == std::string::npos)
    throw UsageError("'" + text + "' is not an id (a positive integer)");
  return text;
}

nlohmann::json get_by_id(const Context& ctx, const std::vector<std::string>& words, const std::string& collection,
                         const std::string& what) {
  const Args args(words, {});
  expect_positionals(args.positionals(), 1, what);
  return ctx.client().get_json("/v1/" + collection + "/" + job_id_arg(args.positionals()[0]));
}

void add_query(std::string& query, const std::string& key, const std::string& value) {
  query += query.empty() ? '?' : '&';
  query += key;
  query += '=';
  query += url_encode(value);
}

void expect_positionals(const std::vector<std::string>& positionals, std::size_t n, const std::string& what) {
  if (positionals.size() < n) throw UsageError("missing " + what);
  if (positionals.size() > n) throw UsageError("unexpected argument '" + positionals[n] + "'");
}

void print_created(const Context& ctx, const nlohmann::json& created) {
  if (ctx.json)
    print_json(ctx.out, created);
  else
    ctx.out << created.value("id", 0LL) << "\n";
}

void print_cancel_answer(const Context& ctx, const std::string& kind, const nlohmann::json& work) {
  if (ctx.json)
    print_json(ctx.out, work);
  else
    ctx.out << kind << " " << cell_at(work, "id") << " " << cell_at(work, "status")
            << (work.value("status", std::string()) == "running" ? " (cancel requested)" : "") << "\n";
}

void note_more_pages(const Context& ctx, const nlohmann::json& page, const std::string& things) {
  if (page.contains("next_cursor") && page["next_cursor"].is_string())
    ctx.err << "(more " << things << " exist; narrow the filters or raise --limit)\n";
}

int status_exit_code(const nlohmann::json& work) {
  const std::string status = work.value("status", std::string());
  return status == "failed" || status == "cancelled" ? exit_job_failed : exit_ok;
}

}  // namespace scree::client
