/*
 * negotiation.pml: a Promela model of row's right-of-way negotiation as implemented (docs/protocol.md, "The model").
 *
 * Three vehicles in lockstep, as `row fleet` runs them: two merging vehicles M0 and M1 that want the same negotiable
 * area, the one in front of the follower f2 of the target lane, and f2 itself. One tick is one step of every vehicle
 * (f2 first, then M0, then M1, then the clock). The channel is a bag of messages: a message sent at tick t can be
 * received from tick t+1 on; on reception the channel may lose it, duplicate it or hold it back (which reorders it),
 * each a bounded number of times. f2's state stream to each merging vehicle may be lost for a bounded number of ticks.
 *
 * Properties (assertions, named P1..P5 in their text; see docs/protocol.md):
 *   P1  a negotiable area never has two owners at one time
 *   P2  no entry into f2's negotiable area without consent or acquiescence of the current f2, none into a forbidden area
 *   P3  acquiescence is never taken while f2's state stream is lost (or f2 accelerates)
 *   P4  every session ends by its deadline; every run ends (no deadlock: spin's end states; no livelock: T_MAX)
 *   P5  FCFS: the loser never enters while the winner contends (P5), and the winner is never shut out of the area by
 *       a grant the responder gave the loser (P5b)
 *   P6  no entry into the area of an f2 that decided against the request, whatever of its answer reached the
 *       merging vehicle (CHECK_P6): protocol version 2's goal (issue 21). Version 1 does not have it: its silence
 *       rule turns a lost reject into acquiescence (model_v1_silence_under_loss finds it)
 *
 * Options (spin -DNAME): the broken variants BROKEN_ACQUIESCE, BROKEN_BUSY, BROKEN_TIE, BROKEN_RECHECK; the fixes and
 * planned behaviour NO_DECLINE (HEAD before the declined phase), BUSY_RETRY; bounds MAX_LOSS, MAX_DUP, MAX_DELAY, MAX_STREAM_LOSS, MAX_GAP_LOSS,
 * MAX_F2_MOVES, MAX_REQUESTS, START_SPREAD, MAX_INTENT_DELAY, INTENT_LOSS, GIVE_UP, T_MAX; NO_Pn switches a property
 * off, CHECK_P5B switches P5b on, CHECK_P6 switches P6 on; V2: a sketch of protocol version 2's recoverable answers
 * (f2's state echoes its answer to each requester's open request and its grant holder; a requester whose response
 * is lost takes the echo; no implicit answer from motion; silence is never acquiescence); NO_SILENT: f2 answers every request with a message
 * (rational and probabilistic responders; no human-like silent answer).
 */

/* ---- bounds (ticks: one tick is one lockstep step; the window is counted in ticks) ------------------------------ */
#ifndef WINDOW
#define WINDOW 3          /* Params::feedback_window: half-open, [sent_at, sent_at + WINDOW) */
#endif
#ifndef LATERAL
#define LATERAL 2         /* ticks of the lateral move; entered (lane_entry_progress) after the first */
#endif
#ifndef MAX_LOSS
#define MAX_LOSS 1        /* messages the channel may lose in a run */
#endif
#ifndef MAX_DUP
#define MAX_DUP 1         /* messages the channel may duplicate */
#endif
#ifndef MAX_DELAY
#define MAX_DELAY 1       /* times the channel may hold a message back by one tick (reordering) */
#endif
#ifndef MAX_INTENT_DELAY
#define MAX_INTENT_DELAY 0 /* 1: MergeIntent may be held back too (MAX_DELAY counts it): the P1 finding */
#endif
#ifndef MAX_STREAM_LOSS
#define MAX_STREAM_LOSS 1 /* ticks in which f2's state does not reach a merging vehicle (stale: older than freshness) */
#endif
#ifndef MAX_GAP_LOSS
#define MAX_GAP_LOSS 1    /* ticks in which a merging vehicle's gap fails Eq 3 rows 1-3 */
#endif
#ifndef MAX_F2_MOVES
#define MAX_F2_MOVES 1    /* ticks in which f2 accelerates or brakes of its own accord */
#endif
#ifndef MAX_REQUESTS
#define MAX_REQUESTS 2    /* requests per merging vehicle */
#endif
#ifndef START_SPREAD
#define START_SPREAD 1    /* each merging vehicle first wants to merge at a tick in 0..START_SPREAD */
#endif
#ifndef GIVE_UP
#define GIVE_UP 255       /* ticks after which a merging vehicle gives up (give_up(): aborted, gave_up); 255: never */
#endif
#ifndef T_MAX
#define T_MAX 20          /* a run still going at T_MAX is a livelock (P4) */
#endif

#define NSLOT 6

/* vehicles */
#define F2 2
#define NOBODY 3

/* message types */
#define M_NONE 0
#define M_REQ 1
#define M_RSP 2
#define M_STATUS 3
#define M_INTENT 4

/* decisions, reasons, phases (values as in idl/row/messages.idl) */
#define D_CONSENT 0
#define D_REJECT 1
#define R_NONE 0
#define R_POLICY 2
#define R_BUSY 3
#define P_STARTED 0
#define P_COMPLETED 1
#define P_RETURNED 2
#define P_ABORTED 3
#define P_DECLINED 4

/* responder answers (row::Answer + "none yet") */
#define A_NONE 0
#define A_CONSENT 1
#define A_REJECT 2
#define A_SILENT_CONSENT 3
#define A_SILENT_REJECT 4

/* f2's acceleration as the others see it */
#define STEADY 0
#define ACCEL 1
#define DECEL 2

/* stages (row::Stage, plus idle before the vehicle wants to merge and elsewhere: gone to another gap) */
#define S_IDLE 0
#define S_ADJ 1
#define S_NEG 2
#define S_ACT 3
#define S_RET 4
#define S_DONE 5
#define S_ABORT 6
#define S_ELSE 7

/* session ends (row::SessionEnd + "open") */
#define E_OPEN 0
#define E_CONSENTED 1
#define E_REJECTED 2
#define E_ACQUIESCED 3
#define E_UNSAFE 4
#define E_CANCELLED 5
#define E_ABORTED 6

/* turns of the lockstep */
#define T_F2 0
#define T_M0 1
#define T_M1 2
#define T_CLOCK 3
#define T_END 4

typedef Msg {
  byte type;
  byte src;
  byte dst;
  byte rid;      /* request id (REQ, RSP, STATUS) */
  byte val;      /* RSP: decision; STATUS: phase; INTENT: since */
  byte reason;   /* RSP: reject reason */
  bool on;       /* INTENT: the signal is on */
  byte holder;   /* ghost (not on the wire): RSP busy: the vehicle f2 had granted its area to */
  byte sent;     /* tick at which it was sent (or held back to) */
};

Msg net[NSLOT];

/* The properties, by name: pan prints the name of the one that fails. -DNO_Pn switches one off; P5b is off unless
 * -DCHECK_P5B (the implementation fails it: docs/protocol.md, "Findings"). */
#define CHECK(tag, e) assert(!tag || (e))
#ifdef NO_P1
bool P1_one_owner = false;
#else
bool P1_one_owner = true;
#endif
#ifdef NO_P2
bool P2_consent_no_forbidden = false;
#else
bool P2_consent_no_forbidden = true;
#endif
#ifdef NO_P3
bool P3_acquiesce_fresh = false;
#else
bool P3_acquiesce_fresh = true;
#endif
#ifdef NO_P4
bool P4_session_ends = false;
bool P4_no_livelock = false;
#else
bool P4_session_ends = true;
bool P4_no_livelock = true;
#endif
#ifdef NO_P5
bool P5_fcfs = false;
#else
bool P5_fcfs = true;
#endif
#ifdef CHECK_P5B
bool P5b_fcfs_winner = true;
#else
bool P5b_fcfs_winner = false;
#endif
#ifdef CHECK_P6
bool P6_no_entry_after_refusal = true;
#else
bool P6_no_entry_after_refusal = false;
#endif
#ifdef CHECK_ENTRY_REACHABLE
bool Nobody_ever_enters = true;   /* a check expects this violated: an entry is reachable (the others are not vacuous) */
#else
bool Nobody_ever_enters = false;
#endif
byte now = 0;
byte turn = T_F2;

/* fault budgets used so far */
byte lost = 0;
byte dups = 0;
byte delays = 0;
byte stream_losses = 0;
byte gap_losses = 0;
byte f2_moves = 0;

/* ---- f2: ResponderEndpoint + its vehicle's motion ---------------------------------------------------------------- */
byte granted = NOBODY;                       /* ResponderEndpoint::granted_to_ */
bool grant[2];                               /* ghost: f2 has given its area to vehicle i and i has not released it */
byte answered[2 * MAX_REQUESTS];             /* ResponderEndpoint::answered_, keyed (requester, request id) */
byte answer_reason[2 * MAX_REQUESTS];
byte shown = A_NONE;                         /* Vehicle::shown_answer_ */
byte shown_until = 0;                        /* Vehicle::shown_until_ */
byte f2_accel = STEADY;                      /* sign of f2's acceleration this tick */

/* f2's state stream as each merging vehicle perceives it */
bool fresh[2];                               /* the newest state is younger than state_freshness */
byte seen_accel[2];                          /* f2's acceleration in the newest state received */
byte seen_answer[2];                         /* V2: f2's answer to my open request, echoed in its newest state */
byte seen_reason[2];                         /* V2: its reason */
byte seen_holder[2];                         /* V2: who holds f2's grant, in its newest state */

/* ---- the merging vehicles: MergingBase / NewStrategy + RequesterSession + FCFS ------------------------------------ */
byte start[2];                               /* tick at which it first wants to merge */
byte stage[2];                               /* MergingBase::stage_ */
byte seen_stage[2];                          /* the other's stage as perceived (previous tick), A4 */
byte began[2];
bool intent_shown[2];                        /* MergingBase::intent_since_ has a value */
byte since[2];                               /* MergingBase::intent_since_ */
bool intent_on[2];                           /* the intent it shows now is active */
bool know_intent[2];                         /* it has received the other's intent */
byte know_since[2];
bool know_active[2];
bool refused[2];                             /* f2 in MergingBase::refused_ */
byte requests[2];                            /* NewStrategy::next_request_ */
byte sess_rid[2];                            /* RequesterSession::request_.request_id */
byte deadline[2];                            /* RequesterSession::deadline_ */
byte sess_end[2];                            /* RequesterSession::end_ */
byte got[2];                                 /* explicit response accepted this tick: 0 none, 1 consent, 2 reject */
byte got_reason[2];
byte got_holder[2];
bool gap_ok[2];                              /* Eq 3 rows 1-3 hold for its gap this tick */
byte lat[2];                                 /* ticks of lateral progress */
bool following[2];
bool yielding[2];                            /* MergingBase::yielding_to_ has a value */                           /* MergingBase::following_f2_ (6.2.1 ii) */

#define terminal(i) (stage[i] >= S_DONE)
#define other(i) (1 - (i))
#define eligible(k, me) (net[k].type != M_NONE && net[k].dst == (me) && net[k].sent < now)

/* FCFS priority of a over b by the intents' since; the tie goes to the smaller id (BROKEN_TIE: no tie rule, so on a
 * tie both vehicles think they have the right-of-way) */
#ifdef BROKEN_TIE
#define prio(sa, a, sb, b) ((sa) < (sb))
#else
#define prio(sa, a, sb, b) ((sa) < (sb) || ((sa) == (sb) && (a) < (b)))
#endif

/* ground truth: a has the right-of-way over b, both showing active intents and b still contending */
#define fcfs_rule(sa, a, sb, b) ((sa) < (sb) || ((sa) == (sb) && (a) < (b)))
#define true_prio(a, b) (intent_on[a] && intent_on[b] && fcfs_rule(since[a], a, since[b], b))

inline send(t, s, d, r, v, why, act, hold) {
  w = 0;
  do
  :: w < NSLOT && net[w].type != M_NONE -> w++
  :: w < NSLOT && net[w].type == M_NONE -> break
  :: w == NSLOT -> assert(false)   /* the bag is full: raise NSLOT */
  od;
  net[w].type = t; net[w].src = s; net[w].dst = d; net[w].rid = r; net[w].val = v; net[w].reason = why;
  net[w].on = act; net[w].holder = hold; net[w].sent = now;
  printf("MSC: t=%d %d sends type=%d to=%d rid=%d val=%d reason=%d on=%d\n", now, s, t, d, r, v, why, act)
}

inline free_slot(k) {
  net[k].type = M_NONE; net[k].src = 0; net[k].dst = 0; net[k].rid = 0; net[k].val = 0; net[k].reason = 0;
  net[k].on = false; net[k].holder = 0; net[k].sent = 0
}

/* The channel at the receiver: pick any message due to `me` (any order), then deliver it, lose it, duplicate it
 * (deliver now and again later) or hold it back a tick. handle_msg processes the message in slot k. */
#ifdef INTENT_LOSS
#define LOSABLE(k) true
#else
#define LOSABLE(k) (net[k].type != M_INTENT)   /* MergeIntent is reliable, transient-local: late perhaps, never lost */
#endif
#define due_after(k, me) (((k) < 1 && eligible(1, me)) || ((k) < 2 && eligible(2, me)) || ((k) < 3 && eligible(3, me)) || ((k) < 4 && eligible(4, me)) || ((k) < 5 && eligible(5, me)))
#if MAX_INTENT_DELAY > 0
#define DELAYABLE(k) true
#else
#define DELAYABLE(k) (net[k].type != M_INTENT)   /* an intent of tick t is heard at t+1 (lockstep's guarantee) */
#endif
#define any_due(me) (eligible(0, me) || eligible(1, me) || eligible(2, me) || eligible(3, me) || eligible(4, me) || eligible(5, me))

inline receive_all(me) {
  do
  :: any_due(me) ->
       k = 0;
       do   /* take this one, or one further on */
       :: eligible(k, me) && !due_after(k, me) -> break
       :: eligible(k, me) && due_after(k, me) -> if :: break :: k++ fi
       :: !eligible(k, me) -> k++
       od;
       if
       :: true -> printf("MSC: t=%d %d receives slot %d (type=%d from %d)\n", now, me, k, net[k].type, net[k].src); handle_msg(me); free_slot(k)
       :: lost < MAX_LOSS && LOSABLE(k) -> printf("MSC: t=%d LOST type=%d from %d to %d\n", now, net[k].type, net[k].src, me); lost++; free_slot(k)
       :: dups < MAX_DUP -> printf("MSC: t=%d DUPLICATED type=%d from %d to %d\n", now, net[k].type, net[k].src, me); dups++; handle_msg(me); net[k].sent = now
       :: delays < MAX_DELAY && DELAYABLE(k) -> printf("MSC: t=%d DELAYED type=%d from %d to %d\n", now, net[k].type, net[k].src, me); delays++; net[k].sent = now
       fi
  :: else -> break
  od
}

/* ---- f2 ------------------------------------------------------------------------------------------------------- */
inline f2_handle() {
  j = net[k].src;
  if
  :: net[k].type == M_REQ ->
       /* ResponderEndpoint::on_request (every request in the model is addressed to f2) */
       q = net[k].rid;
       r = j * MAX_REQUESTS + q - 1;
       if
       :: answered[r] != A_NONE -> skip   /* duplicate: the same answer again, below */
       :: else ->
            if
#ifndef BROKEN_BUSY
            :: granted != NOBODY && granted != j -> answered[r] = A_REJECT; answer_reason[r] = R_BUSY
#endif
            :: else ->
                 if   /* the policy: rational / probabilistic / human-like, any answer */
                 :: answered[r] = A_CONSENT
                 :: answered[r] = A_REJECT; answer_reason[r] = R_POLICY
#ifndef NO_SILENT
                 :: answered[r] = A_SILENT_CONSENT
                 :: answered[r] = A_SILENT_REJECT
#endif
                 fi
            fi;
            if
            :: answered[r] == A_CONSENT || answered[r] == A_SILENT_CONSENT ->
                 granted = j; grant[j] = true;
                 CHECK(P1_one_owner, !(grant[0] && grant[1]))
            :: else
            fi;
            if   /* Vehicle::answer_requests: a silent answer is shown by motion for the window */
            :: answered[r] == A_SILENT_CONSENT || answered[r] == A_SILENT_REJECT ->
                 shown = answered[r]; shown_until = now + WINDOW
            :: else
            fi
       fi;
       if
       :: answered[r] == A_CONSENT -> send(M_RSP, F2, j, q, D_CONSENT, R_NONE, false, NOBODY)
       :: answered[r] == A_REJECT -> send(M_RSP, F2, j, q, D_REJECT, answer_reason[r], false, granted)
       :: else
       fi
  :: net[k].type == M_STATUS ->
       /* ResponderEndpoint::on_status: any phase but started releases the sender's grant */
       if
       :: net[k].val != P_STARTED && granted == j -> granted = NOBODY
       :: else
       fi;
       if
       :: net[k].val != P_STARTED -> grant[j] = false   /* the owner released what it held */
       :: else
       fi
  :: else
  fi
}

inline m_handle() {
  if
  :: net[k].type == M_RSP ->
       /* RequesterSession::on_response: this request, from f2, while open and now < deadline; else ignored */
       if
       :: stage[me] == S_NEG && sess_end[me] == E_OPEN && got[me] == 0 && net[k].rid == sess_rid[me] &&
          now < deadline[me] ->
            got[me] = net[k].val + 1; got_reason[me] = net[k].reason; got_holder[me] = net[k].holder
       :: else
       fi
  :: net[k].type == M_INTENT ->
       know_intent[me] = true; know_since[me] = net[k].val; know_active[me] = net[k].on
  :: else
  fi
}

inline handle_msg(me) {
  if
  :: me == F2 -> f2_handle()
  :: else -> m_handle()
  fi
}

proctype Responder() {
  byte k, w, j, r, q, i;
  byte me = F2;
end_f2:
  do
  :: turn == T_F2 -> atomic {
       receive_all(F2);
       /* Vehicle::driving_acceleration: a silent answer is shown for the window; otherwise f2 drives as it likes */
       if
       :: now < shown_until && shown == A_SILENT_REJECT -> f2_accel = ACCEL
       :: now < shown_until && shown == A_SILENT_CONSENT -> f2_accel = DECEL
       :: else ->
            if
            :: f2_accel = STEADY
            :: f2_moves < MAX_F2_MOVES -> f2_moves++; f2_accel = ACCEL
            :: f2_moves < MAX_F2_MOVES -> f2_moves++; f2_accel = DECEL
            fi
       fi;
       /* the state sample f2 publishes reaches each merging vehicle, or does not */
       i = 0;
       do
       :: i < 2 ->
            if
            :: fresh[i] = true; seen_accel[i] = f2_accel;
#ifdef V2
               /* version 2: the state echoes f2's answer to the requester's open request, and who holds its grant */
               if
               :: sess_rid[i] > 0 -> seen_answer[i] = answered[i * MAX_REQUESTS + sess_rid[i] - 1];
                                     seen_reason[i] = answer_reason[i * MAX_REQUESTS + sess_rid[i] - 1]
               :: else -> seen_answer[i] = A_NONE
               fi;
               seen_holder[i] = granted
#else
               skip
#endif
            :: stream_losses < MAX_STREAM_LOSS -> stream_losses++; fresh[i] = false
            fi;
            i++
       :: else -> break
       od;
       printf("MSC: t=%d F2 granted=%d accel=%d\n", now, granted, f2_accel);
       turn = T_M0
     }
  :: turn == T_END -> break
  od
}

/* ---- a merging vehicle -------------------------------------------------------------------------------------- */
inline start_move(why) {
  /* P1: one owner at a time */
  CHECK(P1_one_owner, !(stage[other(me)] == S_ACT));
  /* P2: consent or acquiescence of the current f2, and no forbidden area */
  CHECK(P2_consent_no_forbidden, (why == E_CONSENTED || why == E_ACQUIESCED) && !refused[me] && gap_ok[me]);
  /* P5: the FCFS loser does not enter while the winner contends */
  CHECK(P5_fcfs, !(true_prio(other(me), me) && (stage[other(me)] == S_ADJ || stage[other(me)] == S_NEG)
           && !refused[other(me)]));
  /* P6: not into the area of an f2 that decided against this request (f2's decision, not what arrived of it) */
  CHECK(P6_no_entry_after_refusal, sess_rid[me] == 0 ||
        (answered[me * MAX_REQUESTS + sess_rid[me] - 1] != A_REJECT &&
         answered[me * MAX_REQUESTS + sess_rid[me] - 1] != A_SILENT_REJECT));
  CHECK(Nobody_ever_enters, false);
  stage[me] = S_ACT; lat[me] = 0; following[me] = false;
  send(M_STATUS, me, F2, sess_rid[me], P_STARTED, R_NONE, false, NOBODY)
}

inline decline() {
  /* the negotiation ended without a move */
#ifndef NO_DECLINE
  send(M_STATUS, me, F2, sess_rid[me], P_DECLINED, R_NONE, false, NOBODY);
#endif
  skip
}

proctype Merger(byte me) {
  byte k, w, j, r, q;
  bool loser, occupied;
end_m:
  do
  :: turn == T_M0 + me -> atomic {
       got[me] = 0;
       if
       :: stage[me] == S_IDLE && now >= start[me] -> stage[me] = S_ADJ; began[me] = now
       :: else
       fi;
       receive_all(me);
       if
       :: stage[me] == S_IDLE || terminal(me) -> skip
       :: else ->
          /* the environment: the gap may fail Eq 3 rows 1-3 this tick */
          if
          :: gap_ok[me] = true
          :: gap_losses < MAX_GAP_LOSS -> gap_losses++; gap_ok[me] = false
          fi;
          if
          :: GIVE_UP < 255 && now - began[me] >= GIVE_UP ->
               /* MergingBase::step after give_up(): aborted, gave_up, the signal off */
               stage[me] = S_ABORT; intent_on[me] = false;
               send(M_STATUS, me, F2, sess_rid[me], P_ABORTED, R_NONE, false, NOBODY);
               send(M_INTENT, me, other(me), 0, since[me], R_NONE, false, NOBODY)
          :: else ->
            if   /* the new strategy shows its intent from its first step */
            :: !intent_shown[me] ->
                 intent_shown[me] = true; since[me] = now; intent_on[me] = true;
                 send(M_INTENT, me, other(me), 0, since[me], R_NONE, true, NOBODY)
            :: else
            fi;
            /* A4: a vehicle in its lateral move (or done) is a vehicle of the target lane: the area is taken */
            occupied = (seen_stage[other(me)] == S_ACT || seen_stage[other(me)] == S_DONE);
            /* FCFS: the other contends and came first */
            loser = (know_intent[me] && know_active[me]
                     && (seen_stage[other(me)] == S_ADJ || seen_stage[other(me)] == S_NEG
                         || seen_stage[other(me)] == S_RET)
                     && prio(know_since[me], other(me), since[me], me));
            if   /* MergingBase::arbitrate: a declined (yielded) status once, when it starts to yield */
            :: loser && !yielding[me] && (stage[me] == S_ADJ || stage[me] == S_NEG) -> yielding[me] = true;
#ifndef NO_DECLINE
                 send(M_STATUS, me, F2, sess_rid[me], P_DECLINED, R_NONE, false, NOBODY)
#else
                 skip
#endif
            :: !loser && (stage[me] == S_ADJ || stage[me] == S_NEG) -> yielding[me] = false
            :: else
            fi;
            if
            :: occupied && (stage[me] == S_ADJ || stage[me] == S_NEG) ->
                 if
                 :: stage[me] == S_NEG -> sess_end[me] = E_CANCELLED; decline()   /* f2 changed */
                 :: else
                 fi;
                 stage[me] = S_ELSE   /* looks for another gap: out of the model */
            :: else ->
              if
              :: stage[me] == S_ADJ ->
                   if
                   :: loser -> skip   /* FCFS: no request while the winner contends */
                   :: !loser && refused[me] -> stage[me] = S_ELSE   /* only another gap is left */
                   :: !loser && !refused[me] && gap_ok[me] && fresh[me] && requests[me] < MAX_REQUESTS ->
                        requests[me]++; sess_rid[me] = requests[me]; sess_end[me] = E_OPEN;
                        deadline[me] = now + WINDOW; stage[me] = S_NEG;
                        send(M_REQ, me, F2, sess_rid[me], 0, R_NONE, false, NOBODY)
                   :: !loser && !refused[me] && requests[me] == MAX_REQUESTS -> stage[me] = S_ELSE   /* model bound */
                   :: else -> skip   /* keeps adjusting */
                   fi
              :: stage[me] == S_NEG ->
                   /* NewStrategy::negotiate */
                   if
                   :: loser -> sess_end[me] = E_CANCELLED   /* FCFS: end_negotiation() cancels (status sent above) */
                   :: else
                   fi;
#ifdef V2
                   if   /* version 2: the response lost, the answer is read from the echo in f2's state */
                   :: sess_end[me] == E_OPEN && got[me] == 0 && fresh[me] && seen_answer[me] != A_NONE ->
                        got[me] = ((seen_answer[me] == A_CONSENT || seen_answer[me] == A_SILENT_CONSENT) -> 1 : 2);
                        got_reason[me] = seen_reason[me]; got_holder[me] = seen_holder[me]
                   :: else
                   fi;
#endif
                   if
                   :: sess_end[me] == E_OPEN && got[me] != 0 ->
                        sess_end[me] = (got[me] == 1 -> E_CONSENTED : E_REJECTED)
                   :: else
                   fi;
                   if
                   :: sess_end[me] == E_OPEN && !gap_ok[me] -> sess_end[me] = E_CANCELLED
                   :: else
                   fi;
#ifndef BROKEN_ACQUIESCE
                   if   /* f2's stream is stale or lost: abort (declined, peer_lost; f2 refused) */
                   :: sess_end[me] == E_OPEN && !fresh[me] -> sess_end[me] = E_ABORTED
                   :: else
                   fi;
#endif
#ifndef V2
                   if   /* RequesterSession::on_observation: implicit answers from f2's motion */
                   :: sess_end[me] == E_OPEN && now < deadline[me] && fresh[me] && seen_accel[me] == ACCEL ->
                        sess_end[me] = E_REJECTED
                   :: sess_end[me] == E_OPEN && now < deadline[me] && fresh[me] && seen_accel[me] == DECEL ->
                        sess_end[me] = E_CONSENTED
                   :: else
                   fi;
#endif
                   if   /* RequesterSession::on_deadline */
                   :: sess_end[me] == E_OPEN && now >= deadline[me] ->
#if defined(V2)
                        sess_end[me] = E_UNSAFE   /* version 2: no answer seen in words or in f2's state: no entry */
#elif defined(BROKEN_ACQUIESCE)
                        sess_end[me] = (seen_accel[me] != ACCEL -> E_ACQUIESCED : E_UNSAFE)
#else
                        sess_end[me] = (fresh[me] && seen_accel[me] != ACCEL -> E_ACQUIESCED : E_UNSAFE)
#endif
                   :: else
                   fi;
                   /* P3: acquiescence only while f2's stream is fresh and f2 is not accelerating */
                   CHECK(P3_acquiesce_fresh, sess_end[me] != E_ACQUIESCED || (fresh[me] && f2_accel != ACCEL));
                   /* P4: a session never outlives its window */
                   CHECK(P4_session_ends, sess_end[me] != E_OPEN || now < deadline[me]);
                   if
                   :: sess_end[me] == E_CONSENTED || sess_end[me] == E_ACQUIESCED ->
#ifdef BROKEN_RECHECK
                        start_move(sess_end[me])
#else
                        if   /* recheck Eq 3 rows 1-3 at this instant */
                        :: gap_ok[me] -> start_move(sess_end[me])
                        :: else -> stage[me] = S_ADJ; decline()
                        fi
#endif
                   :: sess_end[me] == E_ABORTED -> refused[me] = true; stage[me] = S_ADJ; decline()
                   :: sess_end[me] == E_REJECTED || sess_end[me] == E_UNSAFE ->
                        /* P5b: the FCFS winner is not shut out by a grant f2 gave the loser */
                        CHECK(P5b_fcfs_winner, !(got[me] == 2 && got_reason[me] == R_BUSY && got_holder[me] != NOBODY
                                 && true_prio(me, got_holder[me])
#ifdef BUSY_RETRY
                                 && false
#endif
                                ));
#ifdef BUSY_RETRY
                        if   /* busy: the area is not refused, ask again later */
                        :: got[me] == 2 && got_reason[me] == R_BUSY -> skip
                        :: else -> refused[me] = true
                        fi;
#else
                        refused[me] = true;
#endif
                        stage[me] = S_ADJ; decline()
                   :: sess_end[me] == E_CANCELLED && loser -> stage[me] = S_ADJ   /* yielded: status sent above */
                   :: sess_end[me] == E_CANCELLED && !loser -> stage[me] = S_ADJ; decline()
                   :: else
                   fi
              :: stage[me] == S_ACT ->
                   if
                   :: lat[me] == LATERAL ->
                        stage[me] = S_DONE; intent_on[me] = false;
                        send(M_STATUS, me, F2, sess_rid[me], P_COMPLETED, R_NONE, false, NOBODY);
                        send(M_INTENT, me, other(me), 0, since[me], R_NONE, false, NOBODY)
                   :: else ->
                        /* MergingBase::act, Section 6.2.1 (f2's perceived acceleration, fresh or not) */
                        if
                        :: (seen_accel[me] == ACCEL || following[me]) && lat[me] == 0 ->
                             stage[me] = S_RET; refused[me] = true;       /* i: not entered, stop merging */
                             send(M_STATUS, me, F2, sess_rid[me], P_RETURNED, R_NONE, false, NOBODY)
                        :: (seen_accel[me] == ACCEL || following[me]) && lat[me] > 0 ->
                             if
                             :: following[me] = true; lat[me]++             /* ii: space ahead: follow f2, go on */
                             :: stage[me] = S_RET; refused[me] = true;     /* iii: no space ahead: return */
                                send(M_STATUS, me, F2, sess_rid[me], P_RETURNED, R_NONE, false, NOBODY)
                             fi
                        :: else -> lat[me]++
                        fi
                   fi
              :: stage[me] == S_RET ->
                   if
                   :: lat[me] > 0 -> lat[me]--
                   :: else -> stage[me] = S_ADJ
                   fi
              :: else
              fi
            fi
          fi
       fi;
       printf("MSC: t=%d M%d stage=%d session=%d refused=%d loser=%d fresh=%d f2seen=%d gap=%d\n", now, me, stage[me], sess_end[me], refused[me], loser, fresh[me], seen_accel[me], gap_ok[me]);
       turn = (me == 0 -> T_M1 : T_CLOCK)
     }
  :: turn == T_END -> break
  od
}

/* ---- the clock master: the end of a lockstep step ---------------------------------------------------------------- */
proctype Clock() {
end_clock:
  do
  :: turn == T_CLOCK -> atomic {
       CHECK(P1_one_owner, !(stage[0] == S_ACT && stage[1] == S_ACT));
       if
       :: terminal(0) && terminal(1) -> turn = T_END
       :: else ->
            CHECK(P4_no_livelock, now + 1 < T_MAX);
            seen_stage[0] = stage[0]; seen_stage[1] = stage[1];
            now++;
            turn = T_F2
       fi
     }
  :: turn == T_END -> break
  od
}

init {
  atomic {
    /* when each merging vehicle first wants to merge: same tick, or one first */
    if
    :: start[0] = 0; start[1] = 0
#if START_SPREAD > 0
    :: start[0] = 0; start[1] = START_SPREAD
    :: start[0] = START_SPREAD; start[1] = 0
#endif
    fi;
    fresh[0] = true; fresh[1] = true;
    run Responder();
    run Merger(0);
    run Merger(1);
    run Clock()
  }
}
