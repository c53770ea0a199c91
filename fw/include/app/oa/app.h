/**
 * @file
 * @brief The supervisor: the only firmware entry point a board calls.
 *
 * It arbitrates the drives between the host navigation computer and the avoidance
 * (subsumption: avoidance above host navigation), runs the scan loop and the majority poll,
 * executes the motion primitives over the HCTL-1100 driver as appendix 3 does, and talks to the
 * serial terminal (learning sequence, reports, the listing's messages).
 *
 * A board fills a `struct oa_app_board` with its PIA, frame store and serial port, keeps a
 * `const struct oa_app_cfg` (start from oa_app_cfg_default()), calls oa_app_init() once and
 * then oa_app_step() from its main loop, as often as it likes. Nothing waits: every wait of the
 * listing (a key, a frame, a move) is a state.
 *
 * Sequence: at reset the learning-sequence offer ('Q' skips it and keeps the defaults, any
 * other key asks for the calibration board and 'C'); then "Press 'C' to continue"; 'C' resets
 * the motor controllers, stops both motors and hands the drives to the host; then one scan per
 * frame while the host drives. On a first positive scan the unit takes the drives, stops both
 * motors and scans two more frames; it starts the avoidance only if at least 2 of the 3 scans
 * saw the obstacle, else it gives the drives back. During the avoidance each finished move is
 * followed by a settling frame and a poll. DONE: both motors at zero velocity in
 * proportional velocity mode, drives given back, the AGV STATUS REPORT. FAILED: both motors
 * stopped, the drives KEPT (the host must not drive into the obstacle), FAILED DURING TURN or
 * FAILED DURING ADVANCE, the report, and the unit is latched (HALTED). A fault (a move not
 * finished in time, the frame store not delivering, a bus error) is the same safe stop,
 * latched in FAULT with its cause. Latched, the stop is read back (both actual velocities 0
 * within ::OA_APP_STOP_VERIFY_US, else ::OA_APP_EVENT_FAULT_STOP) and the drives stay with the
 * unit until the operator's clear sequence: a lone 'R', the prompt "Clear <cause>? Y/N", a
 * lone 'Y' (see ::OA_APP_CLEAR_QUIET_US); any other byte cancels, no single byte clears.
 * While the host drives, 'R' prints the report; any other byte on the line is ignored.
 *
 * Time: `now_us` is a free-running 32-bit microsecond clock; it wraps after 71.6 minutes and
 * every interval is taken as a wrap-safe unsigned difference, so only intervals (timeouts,
 * at most 2^31 us) matter, never the absolute value.
 */
#ifndef OA_APP_H
#define OA_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "oa/approach.h"
#include "oa/avoid.h"
#include "oa/detect.h"
#include "oa/framestore.h"
#include "oa/guidance.h"
#include "oa/hal.h"
#include "oa/hctl1100.h"
#include "oa/input.h"
#include "oa/motion.h"
#include "oa/nvpage.h"
#include "oa/nvstore.h"
#include "oa/odom.h"
#include "oa/pia.h"
#include "oa/poll.h"
#include "oa/settings.h"
#include "oa/terminal.h"
#include "oa/vision.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Largest oa_app_cfg::move_timeout_us and oa_app_cfg::frame_timeout_us (least: 1). */
#define OA_APP_TIMEOUT_US_MAX 0x7FFFFFFFu
/** @brief Largest oa_app_cfg::settle_frames. */
#define OA_APP_SETTLE_FRAMES_MAX 10u
/** @brief Default oa_app_cfg::recover_wire_fix_mm, mm. */
#define OA_APP_WIRE_FIX_MM_DEFAULT 40u

/**
 * @brief Quiet time on the terminal line before and after each key of the clear sequence.
 *
 * Leaving FAULT or HALTED takes 'R' and then 'Y' to the prompt, each a lone keystroke: no
 * other byte in this time before or after it. Line noise, a burst at line rate, cannot.
 */
#define OA_APP_CLEAR_QUIET_US 250000u
/**
 * @brief Software watchdog of the step loop: a gap longer than this between two
 *        oa_app_step() calls while the unit scans or manoeuvres is ::OA_APP_EVENT_FAULT_WATCHDOG
 *        (the default of the setting oa_detect_cfg::step_watchdog_us).
 */
#define OA_APP_STEP_WATCHDOG_US 200000u
/** @brief How long the clear prompt waits for its 'Y' before it is cancelled. */
#define OA_APP_CLEAR_PROMPT_US 10000000u
/** @brief Largest |actual velocity| (counts per sample, R34H/R35H) read back as stopped (the
 *         default of the setting oa_detect_cfg::stop_vel_counts). */
#define OA_APP_STOP_VEL_COUNTS 0
/** @brief A safe stop not read back on both drives within this time is ::OA_APP_EVENT_FAULT_STOP
 *         (the default of the setting oa_detect_cfg::stop_verify_us). */
#define OA_APP_STOP_VERIFY_US 1000000u

/** @brief Everything the firmware is configured with; const, owned by the board. */
struct oa_app_cfg {
	struct oa_vision_cfg vision; /**< the vision pipeline */
	struct oa_avoid_cfg avoid;   /**< the avoidance state machine */
	struct oa_hctl_cfg hctl;     /**< the motor controllers */
	struct oa_motion_cfg motion; /**< TURN and ADVANCE */
	struct oa_poll_cfg poll;     /**< the majority poll */
	struct oa_detect_cfg detect; /**< the fault detectors' bounds (oa/detect.h) */
	uint32_t move_timeout_us;    /**< a move not finished in this time is a fault, 1..2^31 */
	uint32_t frame_timeout_us;   /**< no new frame in this time while scanning is a fault */
	uint8_t settle_frames;	     /**< frames skipped after a move before its poll, 0..10 */
	bool boot_dialogue;	     /**< run the learning-sequence offer at reset (listing) */
	bool nul_delimiter;	     /**< end each message with a 0 byte (listing) */
	struct oa_odom_cfg odom;     /**< wheel geometry of the odometry (oa/odom.h) */
	struct oa_approach_cfg approach; /**< SAFE: final approach and wire search */
	bool final_approach;		 /**< SAFE: run the approach before every hand-back after
					      an avoidance (default; needs the guidance sensor,
					      oa_app_use_guidance()); false: hand back at DONE */
	/** SAFE with the final approach (setting `recover_wire_fix_mm`, 0..
	 * #OA_APPROACH_OFFSET_MM_MAX, default #OA_APP_WIRE_FIX_MM_DEFAULT; 0 = off): in RECOVER,
	 * a decision with the wire detected by the guidance sensor, where the axle's offset from
	 * it (oa_approach_axle_offset_um()) differs from dead reckoning's deviation by this much
	 * or more, takes that offset as the deviation and the pose's y
	 * (oa_avoid_fix_deviation()). Smaller differences are left to RECOVER and the final
	 * approach: the offset is only as good as the odometry's heading (300 mm * sin(2.5
	 * degrees) = 13 mm), and taken at every decision it held RECOVER in a limit cycle
	 * 20-25 mm off the wire. */
	uint16_t recover_wire_fix_mm;
	bool odometry; /**< SAFE: the avoidance decides on the deviation
			    dead-reckoned from the wheels' actual counts
			    (oa_avoid_set_pose()); false (default): on the thesis'
			    nominal 5 degree / 50 mm sum. The pose itself is
			    always kept with SAFE (oa_app::pose) */
};

/** @brief The board's hardware, as ops structs (see oa/hal.h and oa/pia.h). */
struct oa_app_board {
	struct oa_pia pia;	 /**< the 8255 to the motor-controller board */
	struct oa_framestore fs; /**< the video frame store */
	struct oa_serial serial; /**< the terminal line */
};

/** @brief Supervisor state. */
enum oa_app_state {
	OA_APP_STATE_OFFER = 0, /**< learning-sequence offer shown, waiting for a key */
	OA_APP_STATE_POSITION,	/**< waiting for 'C' with the calibration board in view */
	OA_APP_STATE_LEARN,	/**< learning the template from 8 frames */
	OA_APP_STATE_PRESS_C,	/**< "Press 'C' to continue" shown, waiting */
	OA_APP_STATE_SCAN,	/**< the host drives; one scan per frame */
	OA_APP_STATE_POLL,	/**< drives taken, vehicle stopped, confirming 2 of 3 */
	OA_APP_STATE_MOVING,	/**< a TURN or ADVANCE is running */
	OA_APP_STATE_SETTLE,	/**< move finished, skipping settling frames */
	OA_APP_STATE_MOVE_POLL, /**< polling after a move */
	OA_APP_STATE_HALTED,	/**< avoidance FAILED: stopped, drives kept */
	OA_APP_STATE_FAULT,	/**< a fault: stopped, drives kept */
	OA_APP_STATE_APPROACH,	/**< SAFE: final approach / wire search before the hand-back
				     (oa/approach.h) */
};

/** @brief Events, in the order they can happen; the newest is kept with a sequence number. */
enum oa_app_event {
	OA_APP_EVENT_NONE = 0,	     /**< nothing yet */
	OA_APP_EVENT_RUNNING,	     /**< scan loop started, host has the drives */
	OA_APP_EVENT_LEARNED,	     /**< a template was learned */
	OA_APP_EVENT_LEARN_FAILED,   /**< calibration rejected, defaults kept */
	OA_APP_EVENT_OBSTACLE,	     /**< first positive scan: drives taken, vehicle stopped */
	OA_APP_EVENT_POLL_REJECTED,  /**< fewer than 2 of 3 scans agreed: drives given back */
	OA_APP_EVENT_AVOIDING,	     /**< poll confirmed: avoidance started */
	OA_APP_EVENT_DONE,	     /**< back on the path: drives given back */
	OA_APP_EVENT_FAILED_TURN,    /**< FAILED DURING TURN: stopped, drives kept */
	OA_APP_EVENT_FAILED_ADVANCE, /**< FAILED DURING ADVANCE: stopped, drives kept */
	OA_APP_EVENT_FAULT_MOVE,     /**< a move did not finish in time */
	OA_APP_EVENT_FAULT_FRAME,    /**< the frame store stopped delivering */
	OA_APP_EVENT_FAULT_IO,	     /**< a bus or driver error */
	OA_APP_EVENT_RESUMED,	     /**< the clear sequence after a halt: drives given back */
	OA_APP_EVENT_FAULT_STOP,     /**< a safe stop not read back as stopped on both drives */
	OA_APP_EVENT_FAULT_RESET,    /**< reset during an avoidance: stopped, latched at start */
	OA_APP_EVENT_NV_DEFAULTS,    /**< warning: the non-volatile page was corrupt or of another
					version; defaults in force */
	OA_APP_EVENT_FAULT_BUMPER,   /**< bumper contact (or its input unreadable) */
	OA_APP_EVENT_FAULT_WATCHDOG, /**< the step loop stalled (::OA_APP_STEP_WATCHDOG_US) */
	OA_APP_EVENT_FAULT_FROZEN,   /**< the camera's picture frozen while the vehicle moves */
	OA_APP_EVENT_FAULT_IMPLAUSIBLE, /**< frames all dark, all saturated or noise
					   (oa_app_detect()->bad_kind says which) */
	OA_APP_EVENT_FAULT_STALL,	/**< a wheel's encoder still while its move runs */
	OA_APP_EVENT_FAULT_JUMP,	/**< a wheel's encoder jumped further than it can move */
	OA_APP_EVENT_FAULT_READBACK,	/**< an HCTL-1100 register read back other than written */
	OA_APP_EVENT_FAILED_WIRE,	/**< SAFE: the wire search ended without the wire: stopped,
					   drives kept (HALTED) */
	OA_APP_EVENT_FAULT_SLOW,	/**< the camera's frames come too slowly
					   (oa_detect_cfg::slow_frame_us, slow_frames) */
	OA_APP_EVENT_COUNT,		/**< number of events (not an event) */
};

/** @brief Counters since init. */
struct oa_app_counts {
	uint32_t scans;		 /**< frames scanned */
	uint32_t turns;		 /**< TURN moves finished */
	uint32_t advances;	 /**< ADVANCE moves finished */
	uint32_t detections;	 /**< first positive scans (polls started from the scan loop) */
	uint32_t polls_rejected; /**< of which the poll rejected (false detections) */
	uint32_t avoidances;	 /**< avoidances started */
	uint32_t faults;	 /**< faults */
};

/** @brief Supervisor state, owned by the caller (2128 bytes on the Cortex-M4, 1 KiB of it the
 *         terminal queue). Read only through the accessors (oa_app_get_state(),
 *         oa_app_last_scan(), oa_app_avoid(), oa_app_get_counts(), oa_app_template(),
 *         oa_app_poll(), oa_app_last_event(), oa_app_last_fault(), oa_app_has_drives());
 *         its members are the firmware's own. */
struct oa_app {
	const struct oa_app_cfg *cfg;	 /**< configuration, not copied */
	struct oa_app_board board;	 /**< copied at init */
	struct oa_vision vision;	 /**< vision state */
	struct oa_vision_result scan;	 /**< the last scan */
	struct oa_vision_learn learn;	 /**< calibration in progress */
	struct oa_hctl hctl;		 /**< motor-controller driver */
	struct oa_avoid avoid;		 /**< avoidance state machine */
	struct oa_poll poll;		 /**< majority poll */
	struct oa_terminal term;	 /**< serial terminal */
	struct oa_app_counts counts;	 /**< counters */
	enum oa_app_state state;	 /**< current state */
	enum oa_avoid_cmd move;		 /**< the move running (MOVING) */
	enum oa_avoid_phase shown_phase; /**< phase last announced on the terminal */
	enum oa_app_event event;	 /**< newest event */
	uint32_t event_seq;		 /**< events so far; changes with every event */
	int fault_err;			 /**< the error behind the last fault, 0 or -OA_E... */
	uint32_t since_us;		 /**< start of the current wait (move, frame) */
	uint8_t settle_left;		 /**< settling frames still to skip */
	bool started;			 /**< oa_app_step() has run once (since_us valid) */
	enum oa_app_event latch_cause;	 /**< why FAULT / HALTED latched; NONE otherwise */
	int stop_err;			 /**< the safe stop's own bus error, 0 or -OA_E... */
	uint32_t stop_us;		 /**< when the safe stop was commanded */
	bool stop_verified;		 /**< both drives read back stopped since the latch */
	bool stop_reported;		 /**< ::OA_APP_EVENT_FAULT_STOP raised for this latch */
	uint8_t clear_stage;		 /**< progress of the operator's clear sequence */
	bool rx_seen;			 /**< a byte has been received (last_rx_us valid) */
	bool rx_quiet;			 /**< the byte being handled followed a quiet line */
	uint32_t last_rx_us;		 /**< when the last byte was received */
	uint32_t clear_us;		 /**< when the clear prompt was shown */
	struct oa_nvpage nv;		 /**< the non-volatile page (ops NULL: none) */
	bool nv_avoiding;		 /**< the page says an avoidance is in progress */
	bool reset_latch;		 /**< latch at the first step: reset mid-avoidance */
	struct oa_input bumper;		 /**< the bumper input (ops NULL: none) */
	bool bumper_active;		 /**< the bumper read active at this step */
	uint32_t last_step_us;		 /**< now_us of the previous step (the watchdog) */
	struct oa_detect det;		 /**< the fault detectors' state */
	struct oa_pose pose;		 /**< odometry since the avoidance began (oa/odom.h) */
	struct oa_guidance guidance;	 /**< the host's guidance sensor (ops NULL: none) */
	struct oa_approach approach;	 /**< SAFE: the final approach (APPROACH state) */
	bool approach_moving;		 /**< APPROACH: a move of the approach is running */
	bool approach_settling;		 /**< APPROACH: the move finished, the wheels settle
					      before their positions are read back */
	struct oa_output relay;		 /**< the drive-power relay (ops NULL: none) */
};

/** @brief Type of a settable configuration field. */
enum oa_app_field_type {
	OA_APP_FIELD_UINT = 0, /**< unsigned integer of `size` bytes */
	OA_APP_FIELD_INT = 1,  /**< signed integer of `size` bytes (enums too) */
	OA_APP_FIELD_BOOL = 2, /**< bool, 0 or 1 */
};

/** @brief One configuration field that can be set by name (the harness's `overrides.fw`). */
struct oa_app_cfg_field {
	const char *name;	     /**< the name, e.g. "enough_advances" */
	uint16_t offset;	     /**< byte offset in struct oa_app_cfg */
	uint8_t size;		     /**< size in bytes: 1, 2 or 4 */
	enum oa_app_field_type type; /**< how the bytes are read */
	int32_t min;		     /**< least allowed value */
	int32_t max;		     /**< greatest allowed value */
	const char *doc;	     /**< unit and meaning, one line */
};

/**
 * @brief Fill a configuration with the listing's defaults.
 * @param[out] cfg vision, avoidance and HCTL-1100 defaults of their modules; TURN 290h (+28h
 *             on right turns), ADVANCE 800h; move timeout 10 s, frame timeout 100 ms, one
 *             settling frame, the boot dialogue and NUL delimiters on.
 */
void oa_app_cfg_default(struct oa_app_cfg *cfg);

/**
 * @brief Check a configuration (every module's check and the supervisor's own ranges).
 * @param[in] cfg the configuration.
 * @retval 0 valid.
 * @retval -OA_EINVAL a field out of range, or NULL.
 */
int oa_app_cfg_check(const struct oa_app_cfg *cfg);

/**
 * @brief The table of configuration fields settable by name.
 * @param[out] count number of entries.
 * @return the table, constant, in no particular order.
 */
const struct oa_app_cfg_field *oa_app_cfg_fields(size_t *count);

/**
 * @brief Set a configuration field by name.
 * @param[in,out] cfg the configuration.
 * @param[in] name field name from oa_app_cfg_fields().
 * @param[in] value new value.
 * @retval 0 set.
 * @retval -OA_EINVAL no field has that name (or a NULL argument).
 * @retval -OA_ERANGE value outside the field's min..max; nothing changed.
 */
int oa_app_cfg_set(struct oa_app_cfg *cfg, const char *name, int32_t value);

/**
 * @brief Read a configuration field by name.
 * @param[in] cfg the configuration.
 * @param[in] name field name.
 * @param[out] value the value.
 * @retval 0 read.
 * @retval -OA_EINVAL no field has that name (or a NULL argument).
 */
int oa_app_cfg_get(const struct oa_app_cfg *cfg, const char *name, int32_t *value);

/**
 * @brief Initialise the supervisor; the host keeps the drives.
 *
 * Initialises the vision, the HCTL-1100 driver (PIA mode word, HOST/8031 to the host) and
 * the terminal, and queues the learning-sequence offer (or, without the boot dialogue,
 * "System is Now Running" and goes to the scan loop on the first step).
 *
 * @param[out] app the state.
 * @param[in] cfg configuration; must outlive @p app.
 * @param[in] board the hardware (copied).
 * @retval 0 ready.
 * @retval -OA_EINVAL a NULL argument or an invalid configuration.
 */
int oa_app_init(struct oa_app *app, const struct oa_app_cfg *cfg, const struct oa_app_board *board);

/**
 * @brief Run the supervisor once. Never waits.
 * @param[in,out] app the state.
 * @param[in] now_us free-running microsecond clock (wraps; see the file comment).
 * @retval 0 stepped (faults are states and events, not return values).
 * @retval -OA_EINVAL @p app is NULL.
 */
int oa_app_step(struct oa_app *app, uint32_t now_us);

/**
 * @brief Current state.
 * @param[in] app the state.
 * @return the state.
 */
enum oa_app_state oa_app_get_state(const struct oa_app *app);

/**
 * @brief Name a state.
 * @param[in] state the state.
 * @return a constant lower-case name ("scan", "poll", ...); "unknown" otherwise.
 */
const char *oa_app_state_name(enum oa_app_state state);

/**
 * @brief The last scan result.
 * @param[in] app the state.
 * @return the result (all zero before the first scan), owned by @p app.
 */
const struct oa_vision_result *oa_app_last_scan(const struct oa_app *app);

/**
 * @brief The avoidance state: phase, turnslog (nav.heading_steps), deverror
 *        (nav.deviation_u), destheta, errtheta, canpass, passedyet, side.
 * @param[in] app the state.
 * @return the state machine, owned by @p app.
 */
const struct oa_avoid *oa_app_avoid(const struct oa_app *app);

/**
 * @brief The counters.
 * @param[in] app the state.
 * @return the counters, owned by @p app.
 */
const struct oa_app_counts *oa_app_get_counts(const struct oa_app *app);

/**
 * @brief The vision template in force (the configuration's, a learned or a loaded one).
 * @param[in] app the state.
 * @return the template, owned by @p app.
 */
const struct oa_vision_template *oa_app_template(const struct oa_app *app);

/**
 * @brief The majority poll: scans taken and positives of the poll running or last run.
 * @param[in] app the state.
 * @return the poll, owned by @p app.
 */
const struct oa_poll *oa_app_poll(const struct oa_app *app);

/**
 * @brief The newest event.
 * @param[in] app the state.
 * @param[out] seq when not NULL, the number of events so far (changes with each event).
 * @return the event.
 */
enum oa_app_event oa_app_last_event(const struct oa_app *app, uint32_t *seq);

/**
 * @brief Describe an event.
 * @param[in] event the event.
 * @return a constant one-line text ("obstacle detected, drives taken", ...).
 */
const char *oa_app_event_text(enum oa_app_event event);

/**
 * @brief The error behind the last fault.
 * @param[in] app the state.
 * @return 0 when no fault happened, else a negative OA_E... code (name it with
 *         oa_strerror()).
 */
int oa_app_last_fault(const struct oa_app *app);

/**
 * @brief Why the unit is latched (FAULT or HALTED).
 * @param[in] app the state.
 * @return the event that latched it, ::OA_APP_EVENT_NONE when not latched.
 */
enum oa_app_event oa_app_latch_cause(const struct oa_app *app);

/**
 * @brief Name a latch cause as the clear prompt shows it.
 * @param[in] cause an event from oa_app_latch_cause().
 * @return a constant short text ("fault: move timeout", ...); "unknown" otherwise.
 */
const char *oa_app_cause_name(enum oa_app_event cause);

/**
 * @brief The fault detectors' state: the last scan's digest and statistics, the kind of the
 *        last implausible frame (`bad_kind`, enum oa_detect_frame), the wheel of the last
 *        encoder fault (`wheel`: 0 right, 1 left).
 * @param[in] app the state.
 * @return the state, owned by @p app.
 */
const struct oa_detect *oa_app_detect(const struct oa_app *app);

/**
 * @brief Whether both drives have read back stopped since the latch.
 * @param[in] app the state.
 * @return true once both actual velocities were within ::OA_APP_STOP_VEL_COUNTS of 0.
 */
bool oa_app_stop_verified(const struct oa_app *app);

/**
 * @brief Use a non-volatile page for the template and the "avoidance in progress" flag.
 *
 * Call after oa_app_init() and before the first step. Reads the page once: a valid page puts
 * its template in force; if it says an avoidance was in progress (the unit was reset during
 * one, the vehicle is off its wire) the unit takes the drives at once and, at the first step,
 * resets the controllers, stops both drives and latches FAULT with ::OA_APP_EVENT_FAULT_RESET,
 * whatever oa_app_cfg::boot_dialogue says. An erased page is a first start (defaults, no
 * message); a corrupt page or one of another version keeps the defaults with
 * ::OA_APP_EVENT_NV_DEFAULTS and "Settings page invalid, using defaults" on the terminal.
 * From then on the page is written when an avoidance starts and ends, when a latch is cleared
 * and when a template is learned.
 * @param[in,out] app the state.
 * @param[in] nv the page (copied); its ops may be NULL (no page, nothing happens).
 * @return what the page held (::OA_NV_CORRUPT also when it could not be read).
 */
enum oa_nv_status oa_app_use_nvpage(struct oa_app *app, const struct oa_nvpage *nv);

/**
 * @brief Use the board's bumper input (the subsumption level above the avoidance).
 *
 * Call after oa_app_init(). From then on every oa_app_step() reads it first: contact (or an
 * input that cannot be read) in any state but FAULT / HALTED takes the drives, stops both
 * and latches FAULT with ::OA_APP_EVENT_FAULT_BUMPER in that same step, before keys or frames
 * are looked at; while the contact lasts the latch cannot be cleared.
 * @param[in,out] app the state.
 * @param[in] bumper the input (copied); ops NULL: no bumper.
 * @retval 0 in use.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_app_use_bumper(struct oa_app *app, const struct oa_input *bumper);

/**
 * @brief Use the board's drive-power relay (the motors' supply, energised to run).
 *
 * Call after oa_app_init(). The supervisor closes it (powers the drives) when it starts
 * running (after 'C', or at the first step without the boot dialogue) and when the operator's
 * clear sequence hands the drives back, and opens it in a latch (FAULT or HALTED): as soon as
 * the stop is read back (both drives still, both chips then idle at 0 V), at once when a chip
 * does not take the stop (its command velocity reads back otherwise, or the read fails: only
 * the power can stop that wheel), and when the stop is not verified within
 * oa_detect_cfg::stop_verify_us. Nothing else closes it; its state at reset is the board's
 * (open on a fail-safe board: the drives unpowered until the unit starts). A write error is
 * ignored (the other barriers, the stopped and idled chips, stay).
 * @param[in,out] app the state.
 * @param[in] relay the output (copied); ops NULL: no relay.
 * @retval 0 in use.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_app_use_drive_relay(struct oa_app *app, const struct oa_output *relay);

/**
 * @brief Use the host's guidance sensor (the wire pick-up) for SAFE's final approach.
 *
 * Call after oa_app_init(). With ::OA_AVOID_MODE_SAFE and oa_app_cfg::final_approach, when
 * the avoidance machine ends DONE the supervisor enters ::OA_APP_STATE_APPROACH and runs
 * oa/approach.h with a reading of the sensor every step: the drives go back only with the
 * wire detected and its offset nulled; a search that does not find it halts (HALTED,
 * ::OA_APP_EVENT_FAILED_WIRE, drives kept). Without a sensor (ops NULL) the hand-back at DONE
 * is the thesis' (unchecked).
 * @param[in,out] app the state.
 * @param[in] guidance the sensor (copied); ops NULL: none.
 * @retval 0 in use.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_app_use_guidance(struct oa_app *app, const struct oa_guidance *guidance);

/**
 * @brief The final approach's state (valid in and after ::OA_APP_STATE_APPROACH).
 * @param[in] app the state.
 * @return the approach machine.
 */
const struct oa_approach *oa_app_approach(const struct oa_app *app);

/**
 * @brief Load persisted settings (a record saved by oa_app_save_settings()).
 *
 * Call after oa_app_init() and before the first step. A bad record (erased or corrupted
 * storage) changes nothing: the configuration's template stays in force. Every way out of
 * the boot dialogue other than a successful learning ('Q', no 'C', a rejected calibration)
 * prints "System Now Using Defaults" and puts the configuration's template back, so a board
 * that runs on a stored template turns `boot_dialogue` off.
 * @param[in,out] app the state.
 * @param[in] buf the record.
 * @param[in] len its length in bytes.
 * @retval 0 the stored template is in force.
 * @retval -OA_EBADMSG the record failed its checks (size, magic, version, CRC, template).
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_app_load_settings(struct oa_app *app, const uint8_t *buf, size_t len);

/**
 * @brief Pack the template in force for storage (after ::OA_APP_EVENT_LEARNED).
 * @param[in] app the state.
 * @param[out] buf OA_SETTINGS_SIZE bytes.
 * @retval 0 packed.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_app_save_settings(const struct oa_app *app, uint8_t buf[OA_SETTINGS_SIZE]);

/**
 * @brief Whether the unit holds the drives (the host does not).
 * @param[in] app the state.
 * @return true while the avoidance owns the motor-controller board.
 */
bool oa_app_has_drives(const struct oa_app *app);

#ifdef __cplusplus
}
#endif

#endif /* OA_APP_H */
