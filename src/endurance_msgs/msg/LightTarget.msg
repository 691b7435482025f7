# The docking light tracker's answer for one camera image. header = the image's header
# (stamp = image time, frame_id = camera_up_optical_frame).
Header header
bool found                       # true when a blinking light above threshold was identified
float64 u                        # [px] image column of the target centre (NaN when not found)
float64 v                        # [px] image row of the target centre (NaN when not found)
float64 radius                   # [px] bounding-circle radius
float64 theta_x                  # [rad] angle of the target from the optical axis about the image y axis (positive toward +u)
float64 theta_y                  # [rad] angle from the optical axis about the image x axis (positive toward +v)
int32 score                      # seen/unseen transitions in the track's history
float64 age                      # [s] image stamp minus the stamp of the image the track was last observed in (0 when seen in this image; not found once it exceeds the detector's max_age)
int32 threshold                  # score threshold in force
uint32 track_id                  # identity of the selected track
uint32 num_candidates            # candidates extracted from this image
uint32 num_tracks                # tracks held by the tracker
