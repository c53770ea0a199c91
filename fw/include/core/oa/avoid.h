/**
 * @file
 * @brief The avoidance manoeuvre of the thesis (chapter 8, appendices 3 and 6) as one
 *        non-blocking state machine.
 *
 * The listing's `obstav` is a REPEAT ... UNTIL around LeftOrRight, TURNAGV (with TESTTURN),
 * ADVANCEAGV and RECOVER, each of which waits for its moves. Here every wait is a state: the
 * caller starts the machine with oa_avoid_start() when the poll has confirmed an obstacle, then
 * calls oa_avoid_step() with the newest scan and whether the last commanded move has finished.
 * Each step returns the next primitive: TURN left or right (5 degrees on the spot), ADVANCE
 * (50 mm), WAIT (the move is still running), or the end, DONE or FAILED with its reason.
 *
 * Scans follow moves: the scan passed with `move_done` is the first one taken after the move
 * finished, as in the thesis' Pascal model, where each TURN and ADVANCE redraws the vehicle and
 * checks the light pattern. The 8031 listing's order is not the same: its `turnleft` and
 * `turnright` run `triplescan` before they write the move (the scan that decides the next
 * turn is taken before this turn, not after it), and `straightmove` starts the ADVANCE and
 * scans while it runs, so the listing acts on a view one move older than this machine's and
 * its decisions can differ (one turn more or less at the edge of an obstacle). Setting
 * `listing_order` (oa_avoid_cfg::listing_order) selects the listing's order: each decision
 * after a move is made on the scan passed with the decision before it (the view before that
 * move, as `triplescan` in `turnleft` / `turnright` and during `straightmove` sees it), and
 * the scan passed now is kept for the next decision. The first decision of a manoeuvre uses
 * its own scan in both orders (the listing's detection scan).
 *
 * Sides of a scan: a scan is "from the left" when its left flag is set and neither centre nor
 * right is; "from the right" likewise; anything else that is detected (centre, or both sides,
 * or a full view) counts as centre. The vision unit may raise a side flag for a mid-view
 * obstacle, as the listing does, so a side flag raised with centre is taken as centre.
 *
 * Dead reckoning (struct oa_nav): heading in 5 degree steps, + anticlockwise; deviation in u
 * (ADVANCE / 256), + to the left; both are zero when the machine starts.
 */
#ifndef OA_AVOID_H
#define OA_AVOID_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/nav.h"
#include "oa/odom.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief The side to pass an obstacle on (the listing's `lor`, the Pascal `leftorright`). */
enum oa_side {
	OA_SIDE_LEFT = -1, /**< pass on the left: turn anticlockwise, heading grows */
	OA_SIDE_RIGHT = 1, /**< pass on the right: turn clockwise, heading falls */
};

/** @brief How RECOVER steers when the heading error is zero. */
enum oa_avoid_policy {
	/** The listing and the Pascal model: always turn (err >= 5 one way, else the other), so
	 * the heading dithers between two values on the way back. */
	OA_AVOID_POLICY_THESIS = 0,
	/** No turn when the heading error is 0: advance on the desired heading. */
	OA_AVOID_POLICY_HOLD = 1,
};

/**
 * @brief The manoeuvre's policy (setting `policy`): the thesis' rules as they are, or the
 *        rules of issue 13 that add to them.
 *
 * ::OA_AVOID_MODE_THESIS is today's machine bit for bit (the listing, the replay vectors, the
 * differential model): one aisle limit for both sides (oa_avoid_cfg::aisle_limit_u), the
 * a-priori side for a centre obstacle, and a halt when the first side is blocked.
 * ::OA_AVOID_MODE_SAFE (the default) keeps every thesis rule and adds:
 * - per-side aisle limits (oa_avoid_cfg::aisle_left_u, oa_avoid_cfg::aisle_right_u; 0 = the
 *   common oa_avoid_cfg::aisle_limit_u);
 * - the first side of a centre obstacle by the free space it implies
 *   (oa_avoid_choose_side());
 * - the other side: when TURNAGV fails (turn blocked, turn limit) before the first advance,
 *   the machine turns back through the path and tries the other side once before halting
 *   (a failure there is reported with its own reason; oa_avoid::other_side tells).
 */
enum oa_avoid_mode {
	OA_AVOID_MODE_THESIS = 0, /**< the thesis' rules only, bit-exact with the listing port */
	OA_AVOID_MODE_SAFE = 1,	  /**< thesis rules plus per-side limits and the other side */
};

/** @brief Which recovery table gives the desired heading (see oa/lut.h). */
enum oa_avoid_table {
	OA_AVOID_TABLE_THESIS = 0,    /**< ::oa_lut_recovery_thesis, the listing's table */
	OA_AVOID_TABLE_HYPERBOLA = 1, /**< ::oa_lut_recovery_hyperbola, generated from y = c / x */
};

/** @brief Phase of the manoeuvre (the listing's subroutine being run). */
enum oa_avoid_phase {
	OA_AVOID_PHASE_IDLE = 0,    /**< not started */
	OA_AVOID_PHASE_TURN = 1,    /**< TURNAGV: turning while the obstacle is seen */
	OA_AVOID_PHASE_MARGIN = 2,  /**< TURNAGV: the margin turns after the view cleared */
	OA_AVOID_PHASE_ADVANCE = 3, /**< ADVANCEAGV: advancing past the obstacle */
	OA_AVOID_PHASE_RECOVER = 4, /**< RECOVER: returning to the path */
	OA_AVOID_PHASE_DONE = 5,    /**< back on the path: heading 0, |deviation| < allowable */
	OA_AVOID_PHASE_FAILED = 6,  /**< cannot pass; see ::oa_avoid_fail */
};

/** @brief The primitive the caller is to execute next. */
enum oa_avoid_cmd {
	OA_AVOID_CMD_STOP = 0,	     /**< not started: keep both motors stopped */
	OA_AVOID_CMD_TURN_LEFT = 1,  /**< turn 5 degrees anticlockwise on the spot */
	OA_AVOID_CMD_TURN_RIGHT = 2, /**< turn 5 degrees clockwise on the spot */
	OA_AVOID_CMD_ADVANCE = 3,    /**< advance 50 mm on the current heading */
	OA_AVOID_CMD_WAIT = 4,	     /**< the last move has not finished: call again */
	OA_AVOID_CMD_DONE = 5,	     /**< finished on the path: hand the drives back */
	OA_AVOID_CMD_FAILED = 6,     /**< cannot pass: stop and keep the drives */
};

/** @brief Why the manoeuvre failed. */
enum oa_avoid_fail {
	OA_AVOID_FAIL_NONE = 0,		   /**< not failed */
	OA_AVOID_FAIL_TURN_BLOCKED = 1,	   /**< TESTTURN: new obstacle on the side turned to */
	OA_AVOID_FAIL_TURN_LIMIT = 2,	   /**< TURNAGV reached the maximum turn, still blocked */
	OA_AVOID_FAIL_ADVANCE_BLOCKED = 3, /**< ADVANCEAGV: obstacle from the opposite side */
	OA_AVOID_FAIL_AISLE_LIMIT = 4,	   /**< ADVANCEAGV: |deviation| beyond the aisle limit */
	OA_AVOID_FAIL_RANGE = 5,	   /**< dead reckoning left its representable range */
	OA_AVOID_FAIL_INTERNAL = 6,	   /**< corrupt state (a loud default, never expected) */
};

/** @brief Largest oa_avoid_cfg::enough_advances (least: 1). */
#define OA_AVOID_ENOUGH_ADVANCES_MAX 1000u
/** @brief Largest oa_avoid_cfg::aisle_limit_u and oa_avoid_cfg::allowable_u, u (least: 1). */
#define OA_AVOID_LIMIT_U_MAX 32000u
/** @brief Largest oa_avoid_cfg::side_room_margin_u, u (least: 0). */
#define OA_AVOID_SIDE_MARGIN_U_MAX 32000u
/** @brief Default oa_avoid_cfg::recover_keep_side_u, u. */
#define OA_AVOID_KEEP_SIDE_U_DEFAULT 2560u
/** @brief Default oa_avoid_cfg::recover_keep_back_u, u (0.35 m). */
#define OA_AVOID_KEEP_BACK_U_DEFAULT 1792u
/** @brief Largest oa_avoid_cfg::side_extent_margin_col, columns (least: 0). */
#define OA_AVOID_SIDE_MARGIN_COL_MAX 255u

/**
 * @brief Configuration; defaults (oa_avoid_cfg_default()) are the listing's; ranges are
 *        checked by oa_avoid_cfg_check() only.
 *
 * Listing constants as read from the scanned appendix 3: `enough` 24h, `allowable` 50h,
 * `maxdeverror` 0FFFh. The Pascal model uses 15, 2 and 60 in its own screen units.
 */
struct oa_avoid_cfg {
	uint16_t enough_advances;	/**< ADVANCEAGV: advances that pass an obstacle, 1..1000 */
	uint16_t aisle_limit_u;		/**< largest |deviation| ADVANCEAGV allows, u, 1..32000 */
	uint16_t allowable_u;		/**< RECOVER ends when |deviation| < this, u, 1..32000 */
	uint8_t max_turn_steps;		/**< TURNAGV's limit on |heading|, steps, 1..18 (18 = 90) */
	uint8_t margin_turns;		/**< extra turns after the view clears, 0..18 */
	uint8_t pass_check_advances;	/**< an opposite-side obstacle fails only after this many
					     advances, 0..255 (listing: 4) */
	enum oa_side apriori_side;	/**< side for a centre or full-view obstacle */
	enum oa_avoid_policy policy;	/**< RECOVER's steering when err = 0 */
	enum oa_avoid_table table;	/**< the recovery table */
	enum oa_avoid_mode mode;	/**< setting `policy`: THESIS or SAFE (default) */
	uint16_t aisle_left_u;		/**< SAFE: largest deviation to the left, u, 0..32000;
					     0 = aisle_limit_u (THESIS: always aisle_limit_u) */
	uint16_t aisle_right_u;		/**< SAFE: largest deviation to the right, u, 0..32000;
					     0 = aisle_limit_u (THESIS: always aisle_limit_u) */
	uint16_t side_room_margin_u;	/**< SAFE side choice: the aisle limits decide when they
					     differ by more than this, u, 0..32000 (default 256) */
	uint8_t side_extent_margin_col; /**< SAFE side choice: the code columns decide when
					     the obstacle reaches further to one side of the view
					     centre by more than this, columns, 0..255 (16) */
	/** Setting `listing_order`, 0 or 1: false (default) decides after each move on the scan
	 * taken after it (the Pascal model); true on the scan taken before it (the 8031
	 * listing's order, meant for policy THESIS). */
	bool listing_order;
	/** Setting `recover_keep_side_u`, u, 0..32000 (default below), SAFE only; 0 = off. An
	 * obstacle seen in RECOVER while the heading points back towards the path, with the
	 * vehicle still on the avoidance side and at least this much room left between its
	 * deviation and that side's aisle limit, is passed on that side too: the machine turns
	 * away from the path (without TESTTURN until the heading is on that side, as when it
	 * crosses to the other side) instead of the thesis' LeftOrRight, which takes it across
	 * the path in front of the obstacle. */
	uint16_t recover_keep_side_u;
	/** Setting `recover_keep_back_u`, u, 0..32000 (default below), SAFE: RECOVER keeps its
	 * side (recover_keep_side_u) only while the vehicle has come back towards the path by
	 * less than this since RECOVER began (further back, turning away from the path swings
	 * the rear corner on the path's side into the obstacle just passed); 0 = no bound. */
	uint16_t recover_keep_back_u;
};

/** @brief A scan result as the machine needs it (the vision unit's region flags). */
struct oa_avoid_scan {
	bool detected;	       /**< a code was seen anywhere in the letterbox */
	bool left;	       /**< codes in the left third */
	bool centre;	       /**< codes in mid view only */
	bool right;	       /**< codes in the right third */
	uint8_t leftmost_col;  /**< smallest code column (0 = left edge); 255 with no code */
	uint8_t rightmost_col; /**< greatest code column; 0 with no code */
};

/** @brief Input of one step. */
struct oa_avoid_in {
	struct oa_avoid_scan scan; /**< newest scan, taken after the last move finished */
	bool move_done;		   /**< the last commanded TURN or ADVANCE has finished */
};

/** @brief Output of one step. */
struct oa_avoid_out {
	enum oa_avoid_cmd cmd;	 /**< the primitive to execute */
	enum oa_avoid_fail fail; /**< the reason when cmd is ::OA_AVOID_CMD_FAILED */
};

/**
 * @brief State of the machine, owned by the caller. Read the fields for telemetry; change
 *        them only through the functions below.
 */
struct oa_avoid {
	const struct oa_avoid_cfg *cfg; /**< configuration, owned by the caller, not copied */
	struct oa_nav nav;		/**< heading (`turnslog`) and deviation (`deverror`) */
	enum oa_avoid_phase phase;	/**< current phase, published from `entry`; read only */
	uint8_t entry;			/**< private: the one state variable (phase is derived) */
	enum oa_side side;		/**< side being passed on (`lor`) */
	enum oa_avoid_cmd pending;	/**< move commanded and not yet reported finished */
	enum oa_avoid_fail fail;	/**< failure reason, ::OA_AVOID_FAIL_NONE until failed */
	struct oa_avoid_scan scan;	/**< the last scan the machine decided on */
	bool canpass;			/**< the listing's `canpass` */
	bool passedyet;			/**< the listing's `passedyet` */
	bool recover_turned;		/**< RECOVER: turned, the advance comes next */
	uint8_t margin_left;		/**< margin turns still to make */
	uint16_t howmanysofar;		/**< advances since ADVANCEAGV began (listing) */
	int16_t destheta_deg;		/**< RECOVER's desired heading, degrees, + anticlockwise */
	int16_t errtheta_deg;		/**< RECOVER's error: side * (desired - heading), degrees */
	uint32_t turns;			/**< TURNs commanded since start */
	uint32_t advances;		/**< ADVANCEs commanded since start */
	uint32_t restarts;		/**< times the REPEAT loop went round again */
	bool other_side;		/**< SAFE: the other side is being tried (once) */
	bool crossing;			/**< SAFE: turning back through the path to the other
					     side; TESTTURN waits until the heading is on it */
	struct oa_pose pose;		/**< SAFE: the odometry pose last given with
					     oa_avoid_set_pose() (zero until then) */
	bool pose_valid;		/**< SAFE: oa_avoid_set_pose() was called since start */
	struct oa_avoid_scan before;	/**< listing order: the scan of the last decision, the view
					     before the move under way */
	int16_t recover_dev_u;		/**< SAFE: the deviation when RECOVER last began, u */
};

/**
 * @brief SAFE, in RECOVER only: put the deviation where a measurement says it is (the wire
 *        fix: the guidance sensor sees the wire while the vehicle comes back, and the
 *        supervisor replaces dead reckoning's deviation with the pick-up's, oa/app.h
 *        oa_app_cfg::recover_wire_fix_mm). In any other phase or with ::OA_AVOID_MODE_THESIS
 *        nothing changes.
 * @param[in,out] sm the state.
 * @param[in] deviation_u the measured deviation of the axle, u, + left.
 */
void oa_avoid_fix_deviation(struct oa_avoid *sm, int16_t deviation_u);

/**
 * @brief Fill a configuration with the listing's defaults.
 * @param[out] cfg enough 36, aisle limit 4095 u, allowable 80 u, 90 degree limit, 2 margin
 *             turns, opposite-side check after 4 advances, a-priori side right, THESIS
 *             recovery policy and table; policy (mode) SAFE with both per-side limits 0
 *             (= aisle_limit_u), side margins 256 u and 16 columns.
 */
void oa_avoid_cfg_default(struct oa_avoid_cfg *cfg);

/**
 * @brief Check a configuration.
 * @param[in] cfg the configuration.
 * @retval 0 every field is in its documented range.
 * @retval -OA_EINVAL a field is out of range (or cfg is NULL).
 */
int oa_avoid_cfg_check(const struct oa_avoid_cfg *cfg);

/**
 * @brief Initialise the machine, idle.
 * @param[out] sm the state.
 * @param[in] cfg configuration; must outlive @p sm.
 * @retval 0 ready; oa_avoid_step() returns ::OA_AVOID_CMD_STOP until started.
 * @retval -OA_EINVAL @p cfg fails oa_avoid_cfg_check().
 */
int oa_avoid_init(struct oa_avoid *sm, const struct oa_avoid_cfg *cfg);

/**
 * @brief Start a manoeuvre: zero heading, deviation and counters, `canpass` true.
 *
 * The first oa_avoid_step() afterwards is given the scan that confirmed the obstacle (its
 * `move_done` is ignored, no move is outstanding).
 *
 * @param[in,out] sm an initialised machine, in any phase.
 */
void oa_avoid_start(struct oa_avoid *sm);

/**
 * @brief SAFE: give the machine the odometry pose after the move that has just finished
 *        (oa/odom.h, from the wheels' actual counts); call before oa_avoid_step().
 *
 * With ::OA_AVOID_MODE_SAFE, when the next oa_avoid_step() accounts for the finished move,
 * the deviation it decides on (oa_nav::deviation_u) is the pose's y in u (oa_odom_y_u())
 * instead of the nominal sum of the thesis' sine table; the heading stays in 5 degree steps.
 * With THESIS the pose is kept but not used (the listing's dead reckoning, bit-exact).
 *
 * @param[in,out] sm the machine.
 * @param[in] pose the pose in the avoidance's frame (zeroed at oa_avoid_start()).
 */
void oa_avoid_set_pose(struct oa_avoid *sm, const struct oa_pose *pose);

/**
 * @brief Advance the machine by one decision.
 *
 * When a move is outstanding and @p in says it has not finished, the result is
 * ::OA_AVOID_CMD_WAIT and nothing changes. Otherwise the finished move is accounted for in the
 * dead reckoning and the next primitive is chosen from @p in's scan. After DONE or FAILED
 * every step returns the same again until oa_avoid_start().
 *
 * @param[in,out] sm the machine.
 * @param[in] in newest scan and move status.
 * @param[out] out the next primitive and, for FAILED, the reason.
 * @retval 0 @p out is valid.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_avoid_step(struct oa_avoid *sm, const struct oa_avoid_in *in, struct oa_avoid_out *out);

/**
 * @brief LeftOrRight: the side to pass an obstacle on.
 * @param[in] cfg configuration (the a-priori side).
 * @param[in] scan the scan.
 * @return ::OA_SIDE_RIGHT for an obstacle from the left, ::OA_SIDE_LEFT for one from the
 *         right, the a-priori side for anything else.
 */
enum oa_side oa_avoid_left_or_right(const struct oa_avoid_cfg *cfg,
				    const struct oa_avoid_scan *scan);

/**
 * @brief The aisle limit in force on one side.
 * @param[in] cfg configuration.
 * @param[in] side the side of the deviation (+ deviation is left).
 * @return THESIS: oa_avoid_cfg::aisle_limit_u; SAFE: that side's limit, or aisle_limit_u
 *         when it is 0.
 */
uint16_t oa_avoid_side_limit_u(const struct oa_avoid_cfg *cfg, enum oa_side side);

/**
 * @brief SAFE's first side for an obstacle: by the free space each side implies.
 *
 * An obstacle seen from one side alone is passed on the other (the thesis' LeftOrRight). For
 * any other scan, in order: (1) when the two aisle limits (oa_avoid_side_limit_u()) differ by
 * more than oa_avoid_cfg::side_room_margin_u, the side with the larger limit; (2) when the
 * codes reach further left of the view centre (column 128 - leftmost) than right of it
 * (rightmost - 127), or the other way, by more than oa_avoid_cfg::side_extent_margin_col,
 * the side the obstacle reaches less far into (the thesis' further work 3: its seen extent);
 * (3) the a-priori side. With THESIS this is oa_avoid_left_or_right().
 *
 * @param[in] cfg configuration.
 * @param[in] scan the scan (flags and code columns).
 * @return the side to pass on.
 */
enum oa_side oa_avoid_choose_side(const struct oa_avoid_cfg *cfg, const struct oa_avoid_scan *scan);

/**
 * @brief TESTTURN: whether turning towards @p side can still avoid the obstacle.
 * @param[in] scan the scan after the turn.
 * @param[in] side the side being turned to.
 * @return false when an obstacle is seen from @p side alone, true otherwise.
 */
bool oa_avoid_test_turn(const struct oa_avoid_scan *scan, enum oa_side side);

/**
 * @brief Whether a failure happened while turning (the listing's FAILED DURING TURN) rather
 *        than while advancing (FAILED DURING ADVANCE).
 * @param[in] fail the reason.
 * @return true for ::OA_AVOID_FAIL_TURN_BLOCKED and ::OA_AVOID_FAIL_TURN_LIMIT.
 */
bool oa_avoid_fail_is_turn(enum oa_avoid_fail fail);

/**
 * @brief Name a failure reason for reports.
 * @param[in] fail the reason.
 * @return a constant lower-case name ("turn_blocked", ...); "unknown" for another value.
 */
const char *oa_avoid_fail_name(enum oa_avoid_fail fail);

/**
 * @brief Name a phase for reports.
 * @param[in] phase the phase.
 * @return a constant lower-case name ("idle", "turn", ...); "unknown" for another value.
 */
const char *oa_avoid_phase_name(enum oa_avoid_phase phase);

#ifdef __cplusplus
}
#endif

#endif /* OA_AVOID_H */
