#!/usr/bin/env bash
# kinematics_tracker_test.sh on videos without the in-run barrier (the feet visible up to the
# edge): the tracker's and the kinematics' own accuracy, apart from the occlusion at take-off.
exec bash "$(dirname "$0")/kinematics_tracker_test.sh" "$1" --barrier off
