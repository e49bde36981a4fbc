/* bitmap_text: every GLUT bitmap font, placed with glRasterPos2i, plus a
   multi-line glutBitmapString and a string centred with glutBitmapLength. */
#include <GL/freeglut.h> /* glutBitmapString is freeglut-only */
#include <GL/glu.h>

static int width = 400, height = 300;

static void text(void *font, int x, int y, const char *s)
{
    glRasterPos2i(x, y);
    glutBitmapString(font, (const unsigned char *)s);
}

static void display(void)
{
    const char *centre = "centred with glutBitmapLength";
    int y = height - 24;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    text(GLUT_BITMAP_9_BY_15, 10, y, "9 by 15: The quick brown fox"); y -= 20;
    text(GLUT_BITMAP_8_BY_13, 10, y, "8 by 13: jumps over the lazy dog"); y -= 20;
    glColor3f(1.0f, 0.8f, 0.4f);
    text(GLUT_BITMAP_TIMES_ROMAN_10, 10, y, "Times Roman 10: 0123456789"); y -= 30;
    text(GLUT_BITMAP_TIMES_ROMAN_24, 10, y, "Times Roman 24"); y -= 22;
    glColor3f(0.5f, 1.0f, 0.6f);
    text(GLUT_BITMAP_HELVETICA_10, 10, y, "Helvetica 10: !\"#$%&'()*+,-./"); y -= 18;
    text(GLUT_BITMAP_HELVETICA_12, 10, y, "Helvetica 12: :;<=>?@[\\]^_`{|}~"); y -= 24;
    text(GLUT_BITMAP_HELVETICA_18, 10, y, "Helvetica 18: \xe9\xe8\xfc\xdf\xa9"); y -= 28;
    glColor3f(0.6f, 0.8f, 1.0f);
    text(GLUT_BITMAP_9_BY_15, 10, y, "two lines\nvia glutBitmapString"); y -= 40;
    glColor3f(1.0f, 0.5f, 0.5f);
    glRasterPos2i((width - glutBitmapLength(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)centre)) / 2, 12);
    for (; *centre; ++centre) glutBitmapCharacter(GLUT_BITMAP_HELVETICA_12, *centre);
    glFlush();
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (double)w, 0.0, (double)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(width, height);
    glutCreateWindow("bitmap_text");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
