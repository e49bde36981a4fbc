/* accanti: scene antialiasing with the accumulation buffer. The scene (a
   few lit solids) is drawn several times, each time with the projection
   moved by a fraction of a pixel (the jitter); every pass is added to the
   accumulation buffer with weight 1/passes (glAccum(GL_ACCUM)), and the
   average is copied back (glAccum(GL_RETURN)). Edges come out smoothed.
   'j' cycles 1 -> 4 -> 8 passes, 'r' turns the objects. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

/* sub-pixel offsets in [-0.5, 0.5): a rotated grid for 4 passes, and for
   8 passes one sample per column and per row (x = (i + 0.5) / 8 - 0.5,
   y from a permutation of the rows) */
static const GLfloat jitter4[4][2] = {
    { -0.375f, -0.125f }, { 0.125f, -0.375f }, { 0.375f, 0.125f }, { -0.125f, 0.375f }
};
static GLfloat jitter8[8][2];
static int passes = 1;
static GLfloat spin = 0.0f;
static int width = 1, height = 1;

static void makeJitter8(void)
{
    static const int rows[8] = { 3, 6, 0, 5, 2, 7, 1, 4 };
    int i;
    for (i = 0; i < 8; i++) {
        jitter8[i][0] = ((GLfloat)i + 0.5f) / 8.0f - 0.5f;
        jitter8[i][1] = ((GLfloat)rows[i] + 0.5f) / 8.0f - 0.5f;
    }
}

static void init(void)
{
    GLfloat ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
    GLfloat diffuse[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat position[] = { 0.0f, 3.0f, 3.0f, 0.0f };
    GLfloat modelAmbient[] = { 0.2f, 0.2f, 0.2f, 1.0f };

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, modelAmbient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    makeJitter8();
}

static void material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat c[4];
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

static void drawObjects(void)
{
    glPushMatrix();
    glRotatef(spin, 0.0f, 1.0f, 0.0f);

    glPushMatrix();
    glTranslatef(-0.8f, 0.35f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    material(0.8f, 0.8f, 0.2f);
    glutSolidTorus(0.25, 0.6, 12, 20);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(45.0f, 1.0f, 0.0f, 0.0f);
    material(0.2f, 0.8f, 0.4f);
    glutSolidCube(0.9);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.75f, 0.6f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    material(0.3f, 0.4f, 0.9f);
    glutSolidSphere(0.6, 16, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.8f, -0.7f, 0.25f);
    glScalef(0.65f, 0.65f, 0.65f);
    material(0.9f, 0.3f, 0.7f);
    glutSolidOctahedron();
    glPopMatrix();

    glPopMatrix();
}

/* an orthographic view moved by (dx, dy) pixels */
static void jitteredOrtho(GLfloat dx, GLfloat dy)
{
    GLfloat aspect = (GLfloat)width / (GLfloat)height;
    GLfloat viewW = 4.5f * aspect, viewH = 4.5f;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef(2.0f * dx / (GLfloat)width, 2.0f * dy / (GLfloat)height, 0.0f);
    glOrtho(-viewW / 2.0, viewW / 2.0, -viewH / 2.0, viewH / 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    int i;
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < passes; i++) {
        GLfloat dx = 0.0f, dy = 0.0f;
        if (passes == 4) { dx = jitter4[i][0]; dy = jitter4[i][1]; }
        if (passes == 8) { dx = jitter8[i][0]; dy = jitter8[i][1]; }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        jitteredOrtho(dx, dy);
        drawObjects();
        glAccum(GL_ACCUM, 1.0f / (GLfloat)passes);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'j': passes = passes == 1 ? 4 : passes == 4 ? 8 : 1; break;
    case 'r': spin += 25.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(240, 240);
    glutCreateWindow("accanti");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
