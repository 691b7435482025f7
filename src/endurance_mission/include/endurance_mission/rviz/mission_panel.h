// endurance_mission/MissionPanel: the operator's rviz panel for the mission executive. Shows
// <ns>/mission/state (endurance_msgs/MissionState) and sends the operator's requests
// (<ns>/mission/{start,pause,resume,abort,skip_point,restart_search}, std_srvs/Trigger) off the
// GUI thread, showing the executive's answer. What it shows is also published, as text, on
// ~mission_panel/displayed (std_msgs/String, latched) for logs and tests.
#pragma once

#ifndef Q_MOC_RUN
#include <endurance_msgs/MissionState.h>
#include <ros/ros.h>
#include <rviz/panel.h>

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "endurance_mission/rviz/async_requests.h"
#include "endurance_mission/rviz/panel_view.h"
#endif

class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTimer;
class QWidget;

namespace endurance_mission {

class EnergyBar;

class MissionPanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit MissionPanel(QWidget* parent = nullptr);
  ~MissionPanel() override;

  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private Q_SLOTS:
  void onNamespaceEdited();
  void refresh();
  void request(int which);

 private:
  void subscribe(const std::string& ns);
  void onState(const endurance_msgs::MissionState::ConstPtr& msg);

  std::string ns_;
  ros::NodeHandle nh_;
  ros::Subscriber sub_;
  ros::Publisher displayed_pub_;
  std::string last_displayed_;

  std::mutex mutex_;  // guards state_ and received_
  std::optional<panel::PanelState> state_;
  ros::WallTime received_;

  panel::AsyncRequests requests_;

  QLineEdit* ns_edit_;
  QWidget* state_box_;  // everything the state sets, greyed out when it is stale
  QLabel* state_label_;
  QLabel* reason_label_;
  QLabel* timing_label_;
  QLabel* nav_label_;
  EnergyBar* energy_bar_;
  QLabel* energy_label_;
  QLabel* progress_label_;
  QLabel* ice_pick_label_;
  QListWidget* notes_list_;
  QLabel* age_label_;
  QLabel* answer_label_;
  std::map<panel::Request, QPushButton*> buttons_;
  QTimer* timer_;
};

}  // namespace endurance_mission
