#include "endurance_dock/tracker_evaluation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <istream>
#include <sstream>
#include <unordered_map>

namespace endurance_dock {

bool parseStamp(const std::string& text, int64_t* ns) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  std::size_t j = text.size();
  while (j > i && std::isspace(static_cast<unsigned char>(text[j - 1]))) --j;
  const std::string s = text.substr(i, j - i);
  const std::size_t dot = s.find('.');
  const std::string secs = s.substr(0, dot);
  const std::string frac = dot == std::string::npos ? std::string() : s.substr(dot + 1);
  if (secs.empty() || secs.size() > 12 || frac.size() > 9) {
    return false;
  }
  for (char c : secs + frac) {
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  int64_t nsec = 0;
  for (std::size_t k = 0; k < 9; ++k) {
    nsec = nsec * 10 + (k < frac.size() ? frac[k] - '0' : 0);
  }
  *ns = std::stoll(secs) * 1000000000LL + nsec;
  return true;
}

std::string formatStamp(int64_t ns) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%lld.%09lld", static_cast<long long>(ns / 1000000000LL),
                static_cast<long long>(ns % 1000000000LL));
  return buf;
}

bool parseLabels(std::istream& in, std::vector<LabelRow>* rows, std::string* error) {
  rows->clear();
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty()) {
      continue;
    }
    if (n == 1 && line.rfind("stamp", 0) == 0) {
      continue;  // header
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      cells.push_back(cell);
    }
    if (line.back() == ',') {
      cells.emplace_back();
    }
    LabelRow r;
    if ((cells.size() != 3 && cells.size() != 4) || !parseStamp(cells[0], &r.stamp_ns)) {
      *error = "labels line " + std::to_string(n) +
               ": expected `stamp,u,v[,lit]` with stamp as secs.nnnnnnnnn, got '" + line + "'";
      return false;
    }
    if (cells.size() == 4) {
      if (cells[3] != "0" && cells[3] != "1" && !cells[3].empty()) {
        *error = "labels line " + std::to_string(n) + ": lit must be 0, 1 or empty, got '" +
                 cells[3] + "'";
        return false;
      }
      r.lit = cells[3] != "0";
    }
    const bool has_u = !cells[1].empty();
    const bool has_v = !cells[2].empty();
    if (has_u != has_v) {
      *error = "labels line " + std::to_string(n) + ": u and v must both be given or both empty";
      return false;
    }
    if (has_u) {
      try {
        r.u = std::stod(cells[1]);
        r.v = std::stod(cells[2]);
      } catch (const std::exception&) {
        *error = "labels line " + std::to_string(n) + ": u, v are not numbers: '" + line + "'";
        return false;
      }
      if (!std::isfinite(r.u) || !std::isfinite(r.v)) {
        *error = "labels line " + std::to_string(n) + ": u, v must be finite";
        return false;
      }
      r.has_target = true;
    }
    rows->push_back(r);
  }
  return true;
}

TableOne evaluateTracker(const std::vector<FrameAnswer>& answers,
                         const std::vector<LabelRow>& labels, double gate_px, int* matched) {
  std::unordered_map<int64_t, const LabelRow*> by_stamp;
  for (const LabelRow& r : labels) {
    by_stamp[r.stamp_ns] = &r;
  }
  TableOne t;
  int n_matched = 0;
  bool lit_seen = false;  // the lamp has been lit in view
  bool acquired = false;
  bool in_drop = false;
  bool in_mis = false;
  int acquisition_frames = 0;
  double acquisition_time = 0.0;
  double sum_all = 0.0, sum_ok = 0.0;
  int n_all = 0, n_ok = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const FrameAnswer& a = answers[i];
    ++t.total_frames;
    // Frame duration: to the next image (the last one repeats the previous interval).
    double dt = 0.0;
    if (i + 1 < answers.size()) {
      dt = 1e-9 * static_cast<double>(answers[i + 1].stamp_ns - a.stamp_ns);
    } else if (i > 0) {
      dt = 1e-9 * static_cast<double>(a.stamp_ns - answers[i - 1].stamp_ns);
    }
    const auto it = by_stamp.find(a.stamp_ns);
    const LabelRow* l = it == by_stamp.end() ? nullptr : it->second;
    n_matched += l != nullptr ? 1 : 0;
    if (l == nullptr) {
      in_drop = in_mis = false;
      continue;  // not judged
    }
    if (!l->has_target) {
      // No lamp in the image: any answer is wrong (the controller would steer toward nothing).
      // When the lamp comes back into view, the tracker has to lock again: a new acquisition.
      in_drop = false;
      if (acquired) {
        acquired = false;
        lit_seen = false;
        acquisition_frames = 0;
        acquisition_time = 0.0;
      }
      if (a.found) {
        ++t.stale_answer_frames;
        if (!in_mis) {
          ++t.misclassifications;
        }
        in_mis = true;
        ++t.misclassified_frames;
        t.misclassified_time += dt;
      } else {
        in_mis = false;
      }
      continue;
    }
    ++t.labelled_frames;
    t.lit_frames += l->lit ? 1 : 0;
    lit_seen = lit_seen || l->lit;
    // Acquisition: the time in view from the first lit in-view image to the first answer.
    if (lit_seen && !acquired) {
      if (a.found) {
        acquired = true;
        ++t.acquisitions;
        if (acquisition_time > t.acquisition_time) {
          t.acquisition_frames = acquisition_frames;
          t.acquisition_time = acquisition_time;
        }
      } else {
        ++acquisition_frames;
        acquisition_time += dt;
      }
    }
    if (!a.found) {
      in_mis = false;
      if (acquired && l->lit) {
        if (!in_drop) {
          ++t.drops;
        }
        in_drop = true;
        t.drop_time += dt;
      }
      continue;
    }
    in_drop = false;
    if (!l->lit) {
      // A dark lamp in view: the answer is where it was last seen; a hand label marks only a
      // lamp that can be seen, so the distance is not judged.
      in_mis = false;
      continue;
    }
    const double d = std::hypot(a.u - l->u, a.v - l->v);
    sum_all += d;
    ++n_all;
    if (d > gate_px) {
      if (!in_mis) {
        ++t.misclassifications;
      }
      in_mis = true;
      ++t.misclassified_frames;
      t.misclassified_time += dt;
    } else {
      in_mis = false;
      sum_ok += d;
      ++n_ok;
    }
  }
  if (lit_seen && !acquired && acquisition_time > t.acquisition_time) {
    t.pending_time = acquisition_time;  // in view at the end, not (yet) locked
  }
  t.mean_px_all = n_all > 0 ? sum_all / n_all : -1.0;
  t.mean_px_correct = n_ok > 0 ? sum_ok / n_ok : -1.0;
  if (matched != nullptr) {
    *matched = n_matched;
  }
  return t;
}

std::string tableText(const TableOne& t) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(3);
  os << "Table I (one ascent)\n"
     << "  total frames                         " << t.total_frames << "\n"
     << "  labelled frames (lamp in image)      " << t.labelled_frames << "\n"
     << "  acquisition                          ";
  if (t.acquisition_frames < 0) {
    os << "never\n";
  } else {
    os << t.acquisition_frames << " frames, " << t.acquisition_time << " s\n";
  }
  os << "  drops                                " << t.drops << ", total " << t.drop_time << " s\n"
     << "  misclassifications                   " << t.misclassifications << " ("
     << t.misclassified_frames << " frames), total " << t.misclassified_time << " s\n"
     << "  answers with no lamp in the image    " << t.stale_answer_frames << " frames\n"
     << "  mean distance, all frames            " << t.mean_px_all << " px\n"
     << "  mean distance, without misclassified " << t.mean_px_correct << " px\n";
  return os.str();
}

std::string tableJson(const TableOne& t) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(6);
  os << "{\"total_frames\": " << t.total_frames << ", \"labelled_frames\": " << t.labelled_frames
     << ", \"acquisition_frames\": " << t.acquisition_frames
     << ", \"acquisition_time_s\": " << t.acquisition_time << ", \"drops\": " << t.drops
     << ", \"drop_time_s\": " << t.drop_time << ", \"misclassifications\": " << t.misclassifications
     << ", \"misclassified_frames\": " << t.misclassified_frames
     << ", \"misclassified_time_s\": " << t.misclassified_time
     << ", \"stale_answer_frames\": " << t.stale_answer_frames << ", \"lit_frames\": " << t.lit_frames
     << ", \"acquisitions\": " << t.acquisitions << ", \"pending_time_s\": " << t.pending_time
     << ", \"mean_px_all\": " << t.mean_px_all << ", \"mean_px_correct\": " << t.mean_px_correct
     << "}";
  return os.str();
}

}  // namespace endurance_dock
