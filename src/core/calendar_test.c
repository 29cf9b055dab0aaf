#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "core/calendar.h"

/* Actions record what ran into a log the test inspects. */
typedef struct log_book {
    int count;
    int arguments[64];
    calendar *cal;
} log_book;

static void record(void *context, int argument)
{
    log_book *book = context;
    book->arguments[book->count++] = argument;
}

static void record_and_follow_up(void *context, int argument)
{
    log_book *book = context;
    record(context, argument);
    /* One event due now (same time) and one later. */
    calendar_add(book->cal, 100, record, argument + 1);
    calendar_add(book->cal, 500, record, argument + 2);
}

static void events_run_in_time_order(void **state)
{
    calendar cal = {0};
    log_book book = {0};
    calendar_add(&cal, 300, record, 3);
    calendar_add(&cal, 100, record, 1);
    calendar_add(&cal, 200, record, 2);
    assert_int_equal(calendar_run_due(&cal, 1000, &book), 3);
    assert_int_equal(book.count, 3);
    assert_int_equal(book.arguments[0], 1);
    assert_int_equal(book.arguments[1], 2);
    assert_int_equal(book.arguments[2], 3);
    assert_int_equal(cal.count, 0);
}

static void only_due_events_run_and_are_removed(void **state)
{
    calendar cal = {0};
    log_book book = {0};
    calendar_add(&cal, 100, record, 1);
    calendar_add(&cal, 200, record, 2);
    assert_int_equal(calendar_run_due(&cal, 99, &book), 0);
    assert_int_equal(calendar_run_due(&cal, 100, &book), 1);
    assert_int_equal(calendar_run_due(&cal, 150, &book), 0);
    assert_int_equal(cal.count, 1);
    assert_int_equal(calendar_run_due(&cal, 200, &book), 1);
    assert_int_equal(calendar_run_due(&cal, 10000, &book), 0);
    assert_int_equal(book.count, 2);
}

static void same_time_events_run_in_insertion_order(void **state)
{
    calendar cal = {0};
    log_book book = {0};
    calendar_add(&cal, 50, record, 0);
    for (int i = 1; i <= 5; i++)
        calendar_add(&cal, 100, record, i);
    calendar_add(&cal, 20, record, -1);
    calendar_run_due(&cal, 100, &book);
    assert_int_equal(book.count, 7);
    assert_int_equal(book.arguments[0], -1);
    assert_int_equal(book.arguments[1], 0);
    for (int i = 1; i <= 5; i++)
        assert_int_equal(book.arguments[i + 1], i);
}

static void events_inserted_by_events_run_when_due(void **state)
{
    calendar cal = {0};
    log_book book = {.cal = &cal};
    calendar_add(&cal, 100, record_and_follow_up, 10);
    calendar_add(&cal, 100, record, 20);
    calendar_run_due(&cal, 100, &book);
    /* The follow-up for time 100 was added after the event 20 already
     * waiting at 100, so it runs after it, in the same tick. */
    assert_int_equal(book.count, 3);
    assert_int_equal(book.arguments[0], 10);
    assert_int_equal(book.arguments[1], 20);
    assert_int_equal(book.arguments[2], 11);
    assert_int_equal(cal.count, 1);
    calendar_run_due(&cal, 499, &book);
    assert_int_equal(book.count, 3);
    calendar_run_due(&cal, 500, &book);
    assert_int_equal(book.arguments[3], 12);
}

static void cancel_removes_only_matching_events(void **state)
{
    calendar cal = {0};
    log_book book = {0};
    calendar_add(&cal, 100, record, 1);
    calendar_add(&cal, 200, record, 2);
    calendar_add(&cal, 300, record, 1);
    calendar_add(&cal, 400, record_and_follow_up, 1);
    assert_int_equal(calendar_cancel(&cal, record, 1), 2);
    assert_int_equal(cal.count, 2);
    calendar_cancel(&cal, record_and_follow_up, 1);
    calendar_run_due(&cal, 1000, &book);
    assert_int_equal(book.count, 1);
    assert_int_equal(book.arguments[0], 2);
}

static void full_calendar_refuses_new_events(void **state)
{
    static calendar cal;
    for (int i = 0; i < CALENDAR_CAPACITY; i++)
        assert_true(calendar_add(&cal, i, record, i));
    assert_false(calendar_add(&cal, 5, record, -1));
    log_book book = {0};
    calendar_run_due(&cal, 63, &book);
    assert_int_equal(book.count, 64);
    for (int i = 0; i < 64; i++)
        assert_int_equal(book.arguments[i], i);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(events_run_in_time_order),
        cmocka_unit_test(only_due_events_run_and_are_removed),
        cmocka_unit_test(same_time_events_run_in_insertion_order),
        cmocka_unit_test(events_inserted_by_events_run_when_due),
        cmocka_unit_test(cancel_removes_only_matching_events),
        cmocka_unit_test(full_calendar_refuses_new_events),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
