# Same CDR layout as idl/RecorderProgress.idl (rovsim::msg::RecorderProgress): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/recorder_progress — published by rov_monitor (a recorder): how far its record is
# complete. In lockstep the plant holds t = 0 until lockstep.recorders recorders are ready and
# then never runs more than lockstep.recorder_lead_s of sim time ahead of the slowest, so that
# no writer's history drops a sample the recorder has not yet received
# (docs/processes-and-topics.md).
# TRANSIENT_LOCAL, KEEP_LAST 1 per (vehicle, recorder); published every progress_every_s of
# sim time, when it becomes ready and when it stops.

uint32 vehicle_id            # which vehicle
uint64 recorder_id           # which recorder (random per process)
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] every recorded topic has arrived up to here
int64 source_time_ns         # [ns] wall clock at publish
bool ready                   # it has matched a writer on every recorded topic
bool finished                # it has stopped recording: wait for it no longer
