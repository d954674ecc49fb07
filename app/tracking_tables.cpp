#include "tracking_tables.hpp"

#include <cstdarg>
#include <cstdio>

#include "scenario_play.hpp"

namespace anchorlab::app {
namespace {

using nlohmann::json;

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* pattern, ...) {
  char text[512];
  va_list arguments;
  va_start(arguments, pattern);
  std::vsnprintf(text, sizeof text, pattern, arguments);
  va_end(arguments);
  return text;
}

std::size_t count(const json& object, const char* key) {
  return object.at(key).get<std::size_t>();
}

// "yes", "no", or "–" where the input hid nothing.
const char* outcome(const json& hidden, const char* key) {
  if (!hidden.at("revealed").get<bool>()) {
    return "–";
  }
  return hidden.at(key).get<bool>() ? "yes" : "no";
}

// Sums of one group of results (scenarios or games), and MOTA and IDF1 from the sums.
json pooled(const json& results, bool games) {
  std::size_t inputs = 0, frames = 0, gt = 0, misses = 0, fp = 0, idsw = 0, frag = 0, idtp = 0,
              idfp = 0, idfn = 0, spurious = 0, reacquired = 0, reappearances = 0, revealed = 0,
              right = 0, right_and_reacquired = 0, clean = 0;
  for (const json& r : results) {
    if (r.contains("game") != games) {
      continue;
    }
    ++inputs;
    const json& t = r.at("tracking");
    frames += count(r, "frames");
    gt += count(t, "ground_truth");
    misses += count(t, "misses");
    fp += count(t, "false_positives");
    idsw += count(t, "id_switches");
    frag += count(t, "fragmentations");
    idtp += count(t, "idtp");
    idfp += count(t, "idfp");
    idfn += count(t, "idfn");
    spurious += count(r, "spurious_acquisitions");
    reacquired += count(r, "reacquired_after_unseen");
    reappearances += count(r, "reappearances");
    const json& h = r.at("hidden");
    if (h.at("revealed").get<bool>()) {
      ++revealed;
      right += h.at("right_holder").get<bool>() ? 1 : 0;
      right_and_reacquired +=
          h.at("right_holder").get<bool>() && h.at("reacquired").get<bool>() ? 1 : 0;
    }
    clean += count(t, "id_switches") == 0 && count(r, "spurious_acquisitions") == 0 &&
                     count(r, "reacquired_after_unseen") == count(r, "reappearances")
                 ? 1
                 : 0;
  }
  const double denominator = static_cast<double>(2 * idtp + idfp + idfn);
  return {{"inputs", inputs},
          {"frames", frames},
          {"ground_truth", gt},
          {"misses", misses},
          {"false_positives", fp},
          {"id_switches", idsw},
          {"fragmentations", frag},
          {"mota", gt > 0 ? 1.0 - static_cast<double>(misses + fp + idsw) / gt : 0.0},
          {"idf1", denominator > 0 ? 2.0 * idtp / denominator : 0.0},
          {"id_switches_per_1000_frames", frames > 0 ? 1000.0 * idsw / frames : 0.0},
          {"spurious_acquisitions", spurious},
          {"reacquired_after_unseen", reacquired},
          {"reappearances", reappearances},
          {"revealed", revealed},
          {"right_holder", right},
          {"right_and_reacquired", right_and_reacquired},
          {"right_and_reacquired_share",
           inputs > 0 ? static_cast<double>(right_and_reacquired) / inputs : 0.0},
          {"without_switches_or_spurious_acquisitions", clean}};
}

}  // namespace

json caseJson(const std::string& name, const pipeline::RunSummary& summary, double seconds) {
  json tracking = json::object();
  if (summary.tracking) {
    const pipeline::TrackingResult& t = *summary.tracking;
    tracking = {{"ground_truth", t.ground_truth},
                {"hypotheses", t.hypotheses},
                {"matches", t.matches},
                {"misses", t.misses},
                {"false_positives", t.false_positives},
                {"id_switches", t.id_switches},
                {"fragmentations", t.fragmentations},
                {"mota", t.mota},
                {"idtp", t.idtp},
                {"idfp", t.idfp},
                {"idfn", t.idfn},
                {"idf1", t.idf1}};
  }
  const pipeline::HiddenSpell* spell = firstReveal(summary);
  return {{"scenario", name},
          {"seconds", seconds},
          {"frames", summary.frames},
          {"anchors", summary.anchors},
          {"spurious_acquisitions", summary.spurious_acquisitions},
          {"reacquired_after_unseen", summary.reacquired_after_unseen},
          {"reappearances", summary.reacquired_after_unseen + summary.not_reacquired_after_unseen},
          {"tracking", std::move(tracking)},
          {"hidden",
           {{"revealed", spell != nullptr},
            {"right_holder", spell && spell->rightHolder()},
            {"reacquired", spell && spell->reacquired()},
            {"believed", spell && spell->believed ? json(spell->believed->text()) : json(nullptr)},
            {"probability",
             spell && spell->believed ? json(spell->believed->probability) : json(nullptr)}}}};
}

json trackingTotals(const json& results) {
  return {{"scenarios", pooled(results, false)}, {"games", pooled(results, true)}};
}

std::string trackingTables(const json& document) {
  const json& results = document.at("results");
  std::string scenarios =
      "| scenario | frames | anchors | MOTA | IDF1 | ID switches | fragmentations | spurious "
      "acquisitions | re-acquired after unseen | hidden: right holder | hidden: re-acquired |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::string games =
      "| seed | cups | swaps | speed | swaps of | layout | frames | MOTA | IDF1 | ID switches | "
      "fragmentations | spurious acquisitions | right holder | re-acquired |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const json& r : results) {
    const json& t = r.at("tracking");
    const json& h = r.at("hidden");
    if (!r.contains("game")) {
      scenarios +=
          format("| %s | %zu | %zu | %.3f | %.3f | %zu | %zu | %zu | %zu of %zu | %s | %s |\n",
                 r.at("scenario").get<std::string>().c_str(), count(r, "frames"),
                 count(r, "anchors"), t.at("mota").get<double>(), t.at("idf1").get<double>(),
                 count(t, "id_switches"), count(t, "fragmentations"),
                 count(r, "spurious_acquisitions"), count(r, "reacquired_after_unseen"),
                 count(r, "reappearances"), outcome(h, "right_holder"), outcome(h, "reacquired"));
      continue;
    }
    const json& g = r.at("game");
    games += format(
        "| %llu | %d | %d | %.2f | %s | %s | %zu | %.3f | %.3f | %zu | %zu | %zu | %s | %s |\n",
        g.at("seed").get<unsigned long long>(), g.at("cups").get<int>(), g.at("swaps").get<int>(),
        g.at("speed").get<double>(), g.at("non_neighbour_swaps").get<bool>() ? "any" : "neighbours",
        g.at("layout").get<std::string>().c_str(), count(r, "frames"), t.at("mota").get<double>(),
        t.at("idf1").get<double>(), count(t, "id_switches"), count(t, "fragmentations"),
        count(r, "spurious_acquisitions"), outcome(h, "right_holder"), outcome(h, "reacquired"));
  }
  const json& s = document.at("totals").at("scenarios");
  const json& gm = document.at("totals").at("games");
  std::string text = format("matcher: %s\nperception: %s, reasoning %s, %d job(s), %.0f s\n\n",
                            document.at("matcher").get<std::string>().c_str(),
                            document.at("perception").get<std::string>().c_str(),
                            document.at("reasoning").get<bool>() ? "on" : "off",
                            document.at("jobs").get<int>(), document.at("seconds").get<double>());
  if (count(s, "inputs") > 0) {
    text += scenarios;
    text += format(
        "\nscenarios: %zu of %zu without ID switches or spurious acquisitions and with "
        "every reappearance re-acquired; MOTA %.3f, IDF1 %.3f, %zu ID switches, %zu "
        "spurious acquisitions, %zu of %zu reappearances re-acquired\n\n",
        count(s, "without_switches_or_spurious_acquisitions"), count(s, "inputs"),
        s.at("mota").get<double>(), s.at("idf1").get<double>(), count(s, "id_switches"),
        count(s, "spurious_acquisitions"), count(s, "reacquired_after_unseen"),
        count(s, "reappearances"));
  }
  if (count(gm, "inputs") > 0) {
    text += games;
    text += format(
        "\nshell games: right holder believed and re-acquired in %zu of %zu (%.1f %%); "
        "IDF1 %.3f, MOTA %.3f; %zu ID switches in %zu frames (%.2f per 1000); %zu "
        "spurious acquisitions\n",
        count(gm, "right_and_reacquired"), count(gm, "inputs"),
        100.0 * gm.at("right_and_reacquired_share").get<double>(), gm.at("idf1").get<double>(),
        gm.at("mota").get<double>(), count(gm, "id_switches"), count(gm, "frames"),
        gm.at("id_switches_per_1000_frames").get<double>(), count(gm, "spurious_acquisitions"));
  }
  return text;
}

}  // namespace anchorlab::app
