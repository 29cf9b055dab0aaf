#include "core/calendar.h"

bool calendar_add(calendar *cal, int32_t time_ms, calendar_action action, int32_t argument)
{
    if (cal->count >= CALENDAR_CAPACITY)
        return false;
    /* Latest first. The new event goes above every later one and below
     * every event of the same time, so among equals the first added sits
     * nearest the end and is popped first. */
    int slot = 0;
    while (slot < cal->count && cal->events[slot].time_ms > time_ms)
        slot++;
    for (int i = cal->count; i > slot; i--)
        cal->events[i] = cal->events[i - 1];
    cal->events[slot] = (calendar_event){time_ms, argument, action};
    cal->count++;
    return true;
}

int calendar_run_due(calendar *cal, int32_t now_ms, void *context)
{
    int ran = 0;
    while (cal->count > 0 && cal->events[cal->count - 1].time_ms <= now_ms) {
        calendar_event event = cal->events[--cal->count];
        event.action(context, event.argument);
        ran++;
    }
    return ran;
}

int calendar_cancel(calendar *cal, calendar_action action, int32_t argument)
{
    int kept = 0;
    for (int i = 0; i < cal->count; i++) {
        calendar_event event = cal->events[i];
        if (event.action != action || event.argument != argument)
            cal->events[kept++] = event;
    }
    int removed = cal->count - kept;
    cal->count = kept;
    return removed;
}
