#include "endurance_mission/rviz/mission_panel.h"

#include <std_msgs/String.h>
#include <pluginlib/class_list_macros.hpp>

#include <QColor>
#include <QFont>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <chrono>

#include "endurance_mission/rviz/trigger_call.h"

namespace endurance_mission {

namespace {

constexpr double kStaleAfter = 3.0;     // [s] the executive publishes at >= 1 Hz
constexpr double kServiceWait = 2.0;    // [s] for a service to be advertised
constexpr double kAnswerTimeout = 5.0;  // [s] for the executive's answer
constexpr int kRefreshMs = 250;

}  // namespace

/// Energy left as a bar against the battery's usable capacity, the reserve marked by a line;
/// red below the reserve.
class EnergyBar : public QWidget {
 public:
  explicit EnergyBar(QWidget* parent) : QWidget(parent) { setMinimumHeight(18); }
  void set(double left, double reserve, bool below_reserve) {
    left_ = left;
    reserve_ = reserve;
    below_ = below_reserve;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const QRect r = rect().adjusted(0, 0, -1, -1);
    p.fillRect(r, palette().color(QPalette::Base));
    const QColor fill = !isEnabled() ? QColor(160, 160, 160)
                        : below_     ? QColor(200, 40, 40)
                                     : QColor(40, 160, 70);
    p.fillRect(QRect(r.left(), r.top(), static_cast<int>(left_ * r.width()), r.height()), fill);
    const int x = r.left() + static_cast<int>(reserve_ * r.width());
    p.setPen(QPen(QColor(230, 140, 0), 3));
    p.drawLine(x, r.top(), x, r.bottom());
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(r);
  }

 private:
  double left_ = 0.0, reserve_ = 0.0;
  bool below_ = false;
};

MissionPanel::MissionPanel(QWidget* parent) : rviz::Panel(parent) {
  auto* layout = new QVBoxLayout(this);

  auto* ns_row = new QHBoxLayout;
  ns_row->addWidget(new QLabel("Namespace:"));
  ns_edit_ = new QLineEdit;
  ns_edit_->setPlaceholderText("(rviz's own)");
  ns_edit_->setToolTip("the executive's namespace: <ns>/mission/state, <ns>/mission/<request>");
  ns_row->addWidget(ns_edit_);
  layout->addLayout(ns_row);

  age_label_ = new QLabel("no state received");
  layout->addWidget(age_label_);

  state_box_ = new QWidget;
  auto* form = new QFormLayout(state_box_);
  form->setContentsMargins(0, 0, 0, 0);
  state_label_ = new QLabel("-");
  QFont big = state_label_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.4);
  state_label_->setFont(big);
  form->addRow("State:", state_label_);
  reason_label_ = new QLabel;
  reason_label_->setWordWrap(true);
  form->addRow("Reason:", reason_label_);
  timing_label_ = new QLabel;
  timing_label_->setWordWrap(true);
  form->addRow("Time:", timing_label_);
  nav_label_ = new QLabel;
  form->addRow("Navigation:", nav_label_);
  energy_bar_ = new EnergyBar(state_box_);
  energy_bar_->setToolTip("energy left against the battery; the orange line is the reserve");
  form->addRow("Energy:", energy_bar_);
  energy_label_ = new QLabel;
  energy_label_->setWordWrap(true);
  form->addRow("", energy_label_);
  progress_label_ = new QLabel;
  progress_label_->setWordWrap(true);
  form->addRow("Points:", progress_label_);
  ice_pick_label_ = new QLabel;
  form->addRow("Ice-pick:", ice_pick_label_);
  notes_list_ = new QListWidget;
  notes_list_->setWordWrap(true);
  notes_list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  notes_list_->setMinimumHeight(50);
  notes_list_->setMaximumHeight(110);
  form->addRow("Notes:", notes_list_);
  layout->addWidget(state_box_);

  auto* grid = new QGridLayout;
  int i = 0;
  for (panel::Request r : panel::kRequests) {
    auto* b = new QPushButton(panel::buttonLabel(r));
    b->setToolTip(QString("calls ") + panel::serviceName(r) + " (std_srvs/Trigger)");
    connect(b, &QPushButton::clicked, this, [this, r] { request(static_cast<int>(r)); });
    grid->addWidget(b, i / 2, i % 2);
    buttons_[r] = b;
    ++i;
  }
  layout->addLayout(grid);
  answer_label_ = new QLabel;
  answer_label_->setWordWrap(true);
  layout->addWidget(answer_label_);
  layout->addStretch(1);

  connect(ns_edit_, &QLineEdit::editingFinished, this, &MissionPanel::onNamespaceEdited);
  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, this, &MissionPanel::refresh);
}

MissionPanel::~MissionPanel() { sub_.shutdown(); }

void MissionPanel::onInitialize() {
  displayed_pub_ =
      ros::NodeHandle("~").advertise<std_msgs::String>("mission_panel/displayed", 1, true);
  subscribe(ns_);
  timer_->start(kRefreshMs);
  refresh();
}

void MissionPanel::load(const rviz::Config& config) {
  rviz::Panel::load(config);
  QString ns;
  if (config.mapGetString("Namespace", &ns)) {
    ns_edit_->setText(ns);
    subscribe(ns.toStdString());
  }
}

void MissionPanel::save(rviz::Config config) const {
  rviz::Panel::save(config);
  config.mapSetValue("Namespace", QString::fromStdString(ns_));
}

void MissionPanel::onNamespaceEdited() {
  const std::string ns = ns_edit_->text().trimmed().toStdString();
  if (ns == ns_) return;
  subscribe(ns);
  Q_EMIT configChanged();
}

void MissionPanel::subscribe(const std::string& ns) {
  sub_.shutdown();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_.reset();
  }
  ns_ = ns;
  try {
    nh_ = ros::NodeHandle(ns);
    sub_ = nh_.subscribe("mission/state", 10, &MissionPanel::onState, this);
    answer_label_->setText(QString::fromStdString("listening on " + sub_.getTopic()));
  } catch (const ros::InvalidNameException& e) {
    answer_label_->setText(QString("invalid namespace: ") + e.what());
  }
}

void MissionPanel::onState(const endurance_msgs::MissionState::ConstPtr& m) {
  panel::PanelState s;
  s.plan_name = m->plan_name;
  s.state = m->state;
  s.previous_state = m->previous_state;
  s.reason = m->reason;
  s.time_in_state = m->time_in_state;
  s.elapsed = m->elapsed;
  s.point_index = m->point_index;
  s.points_total = m->points_total;
  s.casts_done = m->casts_done;
  s.points_skipped = m->points_skipped;
  s.ice_pick = m->ice_pick;
  s.nav_mode = m->nav_mode;
  s.horizontal_sigma = m->horizontal_sigma;
  s.distance_travelled = m->distance_travelled;
  s.battery_wh = m->battery_wh;
  s.energy_used_wh = m->energy_used_wh;
  s.energy_left_wh = m->energy_left_wh;
  s.energy_reserve_wh = m->energy_reserve_wh;
  s.notes = m->notes;
  std::lock_guard<std::mutex> lock(mutex_);
  state_ = std::move(s);
  received_ = ros::WallTime::now();
}

void MissionPanel::refresh() {
  std::optional<panel::PanelState> s;
  double age = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = state_;
    if (s) age = (ros::WallTime::now() - received_).toSec();
  }
  const panel::PanelView v = panel::makeView(s, age, kStaleAfter);

  age_label_->setText(QString::fromStdString(v.age));
  age_label_->setStyleSheet(v.stale ? "color: #c02020; font-weight: bold" : "");
  state_box_->setEnabled(!v.stale);
  state_label_->setText(QString::fromStdString(v.state));
  reason_label_->setText(QString::fromStdString(v.reason));
  timing_label_->setText(QString::fromStdString(v.timing));
  nav_label_->setText(QString::fromStdString(v.navigation));
  energy_bar_->set(v.energy_fraction, v.reserve_fraction, v.below_reserve);
  energy_label_->setText(QString::fromStdString(v.energy));
  progress_label_->setText(QString::fromStdString(v.progress));
  ice_pick_label_->setText(QString::fromStdString(v.ice_pick));
  if (notes_list_->count() != static_cast<int>(v.notes.size()) ||
      (notes_list_->count() > 0 &&
       notes_list_->item(notes_list_->count() - 1)->text().toStdString() != v.notes.back())) {
    notes_list_->clear();
    for (const auto& n : v.notes) notes_list_->addItem(QString::fromStdString(n));
    notes_list_->scrollToBottom();
  }
  for (auto& [r, b] : buttons_) b->setEnabled(panel::offered(r, v.state, !v.stale));

  for (const auto& f : requests_.poll()) {
    const char* verdict = !f.outcome.answered ? "no answer"
                          : f.outcome.success ? "accepted"
                                              : "refused";
    std::string text = f.label + ": " + verdict;
    if (!f.outcome.message.empty()) text += ": " + f.outcome.message;
    answer_label_->setText(QString::fromStdString(text));
    answer_label_->setStyleSheet(f.outcome.success ? "color: #207020" : "color: #c02020");
  }

  const std::string displayed =
      panel::describe(v) + "answer: " + answer_label_->text().toStdString() + "\n";
  if (displayed != last_displayed_ && displayed_pub_) {
    std_msgs::String msg;
    msg.data = displayed;
    displayed_pub_.publish(msg);
    last_displayed_ = displayed;
  }
}

void MissionPanel::request(int which) {
  const auto r = static_cast<panel::Request>(which);
  if (r == panel::Request::ABORT &&
      QMessageBox::question(this, "Abort to home",
                            "Abort the mission and return to the melt hole?\nThe remaining "
                            "points are not visited.",
                            QMessageBox::Yes | QMessageBox::No,
                            QMessageBox::No) != QMessageBox::Yes) {
    return;
  }
  const std::string service = panel::serviceName(r);
  const std::string ns = ns_;
  answer_label_->setText(QString::fromStdString(service + ": waiting for the answer"));
  answer_label_->setStyleSheet("");
  requests_.submit(
      service, [ns, service] { return panel::callTrigger(ns, service, kServiceWait); },
      std::chrono::duration<double>(kAnswerTimeout));
}

}  // namespace endurance_mission

PLUGINLIB_EXPORT_CLASS(endurance_mission::MissionPanel, rviz::Panel)
