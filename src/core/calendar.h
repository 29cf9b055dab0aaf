/* calendar.h — the event calendar of SPEC 3.13.
 *
 * A time-sorted list of events, each a time in milliseconds and an action.
 * Every simulation tick runs the events that are due, oldest first (events
 * with the same time in the order they were added), and removes them. An
 * action may add new events; one added for a time already due runs in the
 * same call. Actions switch objects on and off, change camera motion and
 * change scenes.
 *
 *     calendar cal = {0};
 *     calendar_add(&cal, 12000, film_start_beat, BEAT_JOURNEY);
 *     ...each tick: calendar_run_due(&cal, now_ms, film);
 *
 * Storage is a fixed array inside the struct: no allocation, and the whole
 * calendar can be copied or compared as plain data.
 */
#ifndef MM_CORE_CALENDAR_H
#define MM_CORE_CALENDAR_H

#include <stdbool.h>
#include <stdint.h>

#define CALENDAR_CAPACITY 256

typedef void (*calendar_action)(void *context, int argument);

typedef struct calendar_event {
    int32_t time_ms;
    int32_t argument;
    calendar_action action;
} calendar_event;

typedef struct calendar {
    int count;
    /* Sorted latest first, so the next due event is the last one and
     * running it is a pop, not a shift. */
    calendar_event events[CALENDAR_CAPACITY];
} calendar;

/* Returns false when the calendar is full. */
bool calendar_add(calendar *cal, int32_t time_ms, calendar_action action, int32_t argument);

/* Runs and removes every event with time_ms <= now_ms; returns how many ran. */
int calendar_run_due(calendar *cal, int32_t now_ms, void *context);

/* Removes pending events with this action and argument; returns how many. */
int calendar_cancel(calendar *cal, calendar_action action, int32_t argument);

#endif
