/** A lesson's link name (alone in its file so that the state's types can name it without importing the lessons). */
export type LessonId = 'hermite' | 'splines' | 'bases';
