/* surface: a lit NURBS surface drawn through GLU (gluNewNurbsRenderer,
   gluNurbsSurface): a bicubic patch over a 4x4 grid of control points with
   the middle raised, knots 0 0 0 0 1 1 1 1 (i.e. a Bezier patch).
   'c' toggles drawing the control points, 'o' switches GLU_DISPLAY_MODE
   between GLU_FILL and GLU_OUTLINE_POLYGON, 's' changes the sampling
   tolerance, 'x' / 'y' turn the surface. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat ctlpoints[4][4][3];
static GLUnurbsObj *nurb;
static int showPoints = 1;
static GLfloat displayMode = GLU_FILL;
static GLfloat tolerance = 25.0f;
static GLfloat rotX = 330.0f, rotY = 0.0f;

static void makeSurface(void)
{
    int u, v;
    for (u = 0; u < 4; u++) {
        for (v = 0; v < 4; v++) {
            ctlpoints[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctlpoints[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            if ((u == 1 || u == 2) && (v == 1 || v == 2))
                ctlpoints[u][v][2] = 3.0f;
            else
                ctlpoints[u][v][2] = -3.0f;
        }
    }
}

static void nurbsError(GLenum code)
{
    fprintf(stderr, "surface: NURBS error: %s\n", gluErrorString(code));
    exit(1);
}

static void init(void)
{
    GLfloat diffuse[] = { 0.7f, 0.7f, 0.7f, 1.0f };
    GLfloat specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);

    makeSurface();
    nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tolerance);
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, displayMode);
    gluNurbsCallback(nurb, GLU_ERROR, (void (*)(void))nurbsError);
}

static void display(void)
{
    GLfloat knots[8] = { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f };
    int i, j;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rotX, 1.0f, 0.0f, 0.0f);
    glRotatef(rotY, 0.0f, 1.0f, 0.0f);
    glScalef(0.5f, 0.5f, 0.5f);

    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &ctlpoints[0][0][0],
                    4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nurb);

    if (showPoints) {
        glPointSize(5.0f);
        glDisable(GL_LIGHTING);
        glColor3f(1.0f, 1.0f, 0.0f);
        glBegin(GL_POINTS);
        for (i = 0; i < 4; i++)
            for (j = 0; j < 4; j++) glVertex3fv(ctlpoints[i][j]);
        glEnd();
        glEnable(GL_LIGHTING);
    }
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 3.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'c': showPoints = !showPoints; break;
    case 'o':
        displayMode = displayMode == GLU_FILL ? GLU_OUTLINE_POLYGON : GLU_FILL;
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, displayMode);
        break;
    case 's':
        tolerance = tolerance > 10.0f ? 5.0f : 25.0f;
        gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tolerance);
        break;
    case 'x': rotX += 20.0f; break;
    case 'y': rotY += 30.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("surface");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
