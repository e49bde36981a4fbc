/* picksquare: picking with the selection buffer. A 3x3 board of squares;
   each left click is turned into a small pick region (gluPickMatrix) around
   the pointer, the board is drawn again in GL_SELECT mode with the row and
   the column of each square as two names on the name stack, and the hit
   records say which square is under the pointer. That square changes
   colour (dark -> red -> yellow -> dark). The hits are printed. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define BUFSIZE 64
static int board[3][3];

/* draw the board; in GL_SELECT mode the names identify each square */
static void drawSquares(GLenum mode)
{
    GLuint i, j;
    for (i = 0; i < 3; i++) {
        if (mode == GL_SELECT) glLoadName(i);
        for (j = 0; j < 3; j++) {
            if (mode == GL_SELECT) glPushName(j);
            switch (board[i][j]) {
            case 0: glColor3f(0.2f, 0.2f, 0.3f); break;
            case 1: glColor3f(0.9f, 0.2f, 0.2f); break;
            default: glColor3f(0.9f, 0.9f, 0.2f); break;
            }
            glRecti((GLint)i * 10 + 1, (GLint)j * 10 + 1, (GLint)i * 10 + 9, (GLint)j * 10 + 9);
            if (mode == GL_SELECT) glPopName();
        }
    }
}

/* each hit record: the number of names, min and max depth, the names */
static void processHits(GLint hits, const GLuint buffer[])
{
    const GLuint *ptr = buffer;
    GLint h;
    printf("picksquare: %d hit(s)\n", hits);
    for (h = 0; h < hits; h++) {
        GLuint names = *ptr++, k, ii = 0, jj = 0;
        ptr += 2; /* z1, z2 */
        for (k = 0; k < names; k++) {
            if (k == 0) ii = *ptr;
            if (k == 1) jj = *ptr;
            ptr++;
        }
        if (names == 2) {
            printf("  square %u %u\n", ii, jj);
            board[ii][jj] = (board[ii][jj] + 1) % 3;
        }
    }
}

static void pickSquares(int button, int state, int x, int y)
{
    GLuint selectBuf[BUFSIZE];
    GLint hits;
    GLint viewport[4];

    if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN) return;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(BUFSIZE, selectBuf);
    (void)glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);

    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    /* a 5x5 pixel region around the pointer (y flipped to GL's origin) */
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
    gluOrtho2D(0.0, 30.0, 0.0, 30.0);
    drawSquares(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    hits = glRenderMode(GL_RENDER);
    processHits(hits, selectBuf);
    glutPostRedisplay();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    drawSquares(GL_RENDER);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 30.0, 0.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(150, 150);
    glutCreateWindow("picksquare");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(pickSquares);
    glutMainLoop();
    return 0;
}
