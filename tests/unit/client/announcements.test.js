import { mapShared } from './import-map.js';

mapShared('protocol.js', 'game/announcements.js');
const { shownAnnouncement, ANNOUNCEMENT_MS, BIG_ANNOUNCEMENT_MS } =
  await import('../../../client/game/announcements.js');
const { announcementText } = await import('../../../shared/game/announcements.js');

const message = (fields) => ({
  v: 1,
  type: 'announcement',
  playerId: 'p2',
  name: 'Grace',
  ...fields,
});

describe('the announcements shown', () => {
  test("say the server's sentence, naming the player", () => {
    const shown = shownAnnouncement(
      message({ kind: 'left', reason: 'left', text: 'Grace left' }),
      'p1',
    );
    expect(shown).toEqual({
      kind: 'left',
      playerId: 'p2',
      text: 'Grace left',
      big: false,
      durationMs: ANNOUNCEMENT_MS,
    });
  });

  test('without a text, the same sentence from the shared rule', () => {
    for (const fields of [
      { kind: 'disconnected' },
      { kind: 'back' },
      { kind: 'left', reason: 'expired' },
      { kind: 'holed', strokes: 2, score: 'birdie' },
      { kind: 'holed', strokes: 7, score: null },
    ]) {
      const shown = shownAnnouncement(message(fields), 'p1');
      expect(shown?.text).toBe(announcementText(/** @type {any} */ (message(fields))));
      expect(shown?.text).toContain('Grace');
    }
  });

  test('an ace, an albatross and an eagle are big; a birdie or a par are not', () => {
    const holed = (score, strokes) =>
      shownAnnouncement(message({ kind: 'holed', strokes, score }), 'p1');
    expect(holed('ace', 1)).toMatchObject({
      big: true,
      text: 'Grace: hole in one!',
      durationMs: BIG_ANNOUNCEMENT_MS,
    });
    expect(holed('albatross', 2)?.big).toBe(true);
    expect(holed('eagle', 2)?.big).toBe(true);
    expect(holed('birdie', 2)).toMatchObject({ big: false, text: 'Grace: birdie' });
    expect(holed('par', 3)?.big).toBe(false);
    expect(holed(null, 9)).toMatchObject({ big: false, text: 'Grace holed out in 9' });
  });

  test('your own connection is not news to you, your own score is', () => {
    expect(shownAnnouncement(message({ kind: 'disconnected' }), 'p2')).toBeNull();
    expect(shownAnnouncement(message({ kind: 'back' }), 'p2')).toBeNull();
    expect(
      shownAnnouncement(message({ kind: 'holed', strokes: 1, score: 'ace' }), 'p2'),
    ).toMatchObject({
      big: true,
    });
    expect(shownAnnouncement(message({ kind: 'back' }), null)?.text).toBe('Grace is back');
  });

  test('a message without a kind or a name is not shown', () => {
    expect(shownAnnouncement({ type: 'announcement', name: 'Grace' }, null)).toBeNull();
    expect(shownAnnouncement({ type: 'announcement', kind: 'left' }, null)).toBeNull();
    expect(shownAnnouncement(null, null)).toBeNull();
  });
});
